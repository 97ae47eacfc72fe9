#include "robots/surface_cloud.hpp"

#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace armsight {

void WritePcd(const SurfaceCloud& cloud, const std::string& path) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << "# .PCD v0.7 - Point Cloud Data file format (written by armsight)\n"
      << "VERSION 0.7\n"
      << "FIELDS x y z normal_x normal_y normal_z curvature\n"
      << "SIZE 4 4 4 4 4 4 4\nTYPE F F F F F F F\nCOUNT 1 1 1 1 1 1 1\n"
      << "WIDTH " << cloud.size() << "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\n"
      << "POINTS " << cloud.size() << "\nDATA binary\n";
  for (size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3f p = cloud.points[i].cast<float>();
    const Eigen::Vector3f n = i < cloud.normals.size()
                                  ? Eigen::Vector3f(cloud.normals[i].cast<float>())
                                  : Eigen::Vector3f::Zero();
    const float rec[7] = {p.x(), p.y(), p.z(), n.x(), n.y(), n.z(), 0.0f};
    out.write(reinterpret_cast<const char*>(rec), sizeof(rec));
  }
  if (!out) throw std::runtime_error("error writing " + path);
}

SurfaceCloud ReadPcd(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read PCD " + path);
  std::vector<std::string> fields;
  std::vector<int> sizes;
  std::string type_line, data;
  size_t points = 0;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    if (key == "FIELDS") {
      for (std::string f; ls >> f;) fields.push_back(f);
    } else if (key == "SIZE") {
      for (int s; ls >> s;) sizes.push_back(s);
    } else if (key == "TYPE") {
      for (std::string t; ls >> t;) {
        if (t != "F")
          throw std::runtime_error(path + ": only float fields are supported, got " + t);
      }
    } else if (key == "COUNT") {
      for (int c; ls >> c;) {
        if (c != 1) throw std::runtime_error(path + ": only COUNT 1 fields are supported");
      }
    } else if (key == "POINTS") {
      ls >> points;
    } else if (key == "DATA") {
      ls >> data;
      break;
    }
  }
  std::map<std::string, size_t> index;
  for (size_t i = 0; i < fields.size(); ++i) index[fields[i]] = i;
  for (const char* f : {"x", "y", "z"}) {
    if (!index.count(f)) throw std::runtime_error(path + ": PCD has no field '" + f + "'");
  }
  for (int s : sizes) {
    if (s != 4) throw std::runtime_error(path + ": only 4-byte float fields are supported");
  }
  const bool has_normals =
      index.count("normal_x") && index.count("normal_y") && index.count("normal_z");
  SurfaceCloud cloud;
  std::vector<float> rec(fields.size());
  for (size_t k = 0; k < points; ++k) {
    if (data == "binary") {
      in.read(reinterpret_cast<char*>(rec.data()), static_cast<std::streamsize>(rec.size() * 4));
    } else if (data == "ascii") {
      for (auto& v : rec) in >> v;
    } else {
      throw std::runtime_error(path + ": unsupported PCD DATA '" + data + "'");
    }
    if (!in)
      throw std::runtime_error(path + ": truncated after " + std::to_string(k) + " of " +
                               std::to_string(points) + " points");
    cloud.points.emplace_back(rec[index["x"]], rec[index["y"]], rec[index["z"]]);
    if (has_normals) {
      cloud.normals.emplace_back(rec[index["normal_x"]], rec[index["normal_y"]],
                                 rec[index["normal_z"]]);
    }
  }
  return cloud;
}

}  // namespace armsight
