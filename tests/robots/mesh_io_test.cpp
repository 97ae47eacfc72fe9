#include "robots/mesh_io.hpp"
#include "robots/primitives.hpp"
#include "robots/robot_model.hpp"
#include "robots/urdf_loader.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>

namespace armsight {
namespace {
using test::TempDir;

void ExpectBounds(const Mesh& m, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double tol) {
  const auto b = Bounds(m);
  EXPECT_LT((b.min() - lo).norm(), tol) << b.min().transpose();
  EXPECT_LT((b.max() - hi).norm(), tol) << b.max().transpose();
}

TEST(MeshIo, StlRoundTripKeepsTrianglesBoundsAndClosedness) {
  TempDir dir;
  const Mesh box = MakeBox({0.3, 0.18, 0.17});
  WriteStl(box, dir / "box.stl");
  const Mesh loaded = LoadMesh(dir / "box.stl");
  EXPECT_EQ(loaded.triangles.size(), 12u);
  ExpectBounds(loaded, {-0.15, -0.09, -0.085}, {0.15, 0.09, 0.085}, 1e-6);
  EXPECT_TRUE(IsClosedAndConsistent(loaded));  // vertices re-joined by position
  EXPECT_NEAR(SignedVolume(loaded), 0.3 * 0.18 * 0.17, 1e-8);
}

TEST(MeshIo, ObjRoundTrip) {
  TempDir dir;
  const Mesh cyl = MakeCylinder(0.05, 0.2, 24);
  WriteObj(cyl, dir / "cyl.obj");
  const Mesh loaded = LoadMesh(dir / "cyl.obj");
  EXPECT_EQ(loaded.triangles.size(), cyl.triangles.size());
  ExpectBounds(loaded, Bounds(cyl).min(), Bounds(cyl).max(), 1e-8);
  EXPECT_TRUE(IsClosedAndConsistent(loaded));
}

// A COLLADA file as CAD exporters write it: a node transform, a unit of centimetres and Z_UP.
TEST(MeshIo, ColladaWithNodeTransformAndUnit) {
  TempDir dir;
  const std::string dae = R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="centimeter" meter="0.01"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries>
    <geometry id="tet" name="tet"><mesh>
      <source id="tet-pos"><float_array id="tet-pos-array" count="12">0 0 0 10 0 0 0 20 0 0 0 30</float_array>
        <technique_common><accessor source="#tet-pos-array" count="4" stride="3">
          <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
        </accessor></technique_common></source>
      <vertices id="tet-vtx"><input semantic="POSITION" source="#tet-pos"/></vertices>
      <triangles count="4"><input semantic="VERTEX" source="#tet-vtx" offset="0"/>
        <p>0 2 1 0 1 3 0 3 2 1 2 3</p></triangles>
    </mesh></geometry>
  </library_geometries>
  <library_visual_scenes><visual_scene id="Scene" name="Scene">
    <node id="n" name="n"><matrix>1 0 0 5 0 1 0 0 0 0 1 0 0 0 0 1</matrix>
      <instance_geometry url="#tet"/></node>
  </visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#Scene"/></scene>
</COLLADA>)";
  test::WriteText(dir / "tet.dae", dae);
  const Mesh m = LoadMesh(dir / "tet.dae");
  EXPECT_EQ(m.triangles.size(), 4u);
  // 5 cm node offset along x; sizes 10/20/30 cm; z stays up (URDF meshes are in the link frame).
  ExpectBounds(m, {0.05, 0, 0}, {0.15, 0.2, 0.3}, 1e-6);
  EXPECT_TRUE(IsClosedAndConsistent(m));
  EXPECT_GT(SignedVolume(m), 0);
}

TEST(MeshIo, MissingAndBrokenFilesAreClearErrors) {
  TempDir dir;
  try {
    LoadMesh(dir / "nope.stl");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "mesh file not found: " + (dir / "nope.stl"));
  }
  test::WriteText(dir / "junk.stl", "solid junk\n this is not a facet\n");
  try {
    LoadMesh(dir / "junk.stl");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(dir / "junk.stl"), std::string::npos) << e.what();
  }
}

TEST(MeshIo, EmptyNanAndTriangleFreeFilesNameTheFile) {
  TempDir dir;
  const auto error = [&](const std::string& name, const std::string& text) {
    test::WriteText(dir / name, text);
    return test::ErrorOf([&] { LoadMesh(dir / name); });
  };
  EXPECT_EQ(error("empty.stl", ""), "cannot read mesh " + (dir / "empty.stl") + ": File is empty");
  EXPECT_EQ(error("nan.obj", "v 0 0 0\nv 1 0 0\nv 0 nan 0\nf 1 2 3\n"),
            "mesh " + (dir / "nan.obj") + ": vertex 2 is not finite (0 nan 0)");
  EXPECT_EQ(error("inf.obj", "v 0 0 0\nv 1 0 0\nv 0 1 inf\nf 1 2 3\n"),
            "mesh " + (dir / "inf.obj") + ": vertex 2 is not finite (0 1 inf)");
  // Points and lines only: no surface.
  EXPECT_EQ(error("lines.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nl 2 3\n"),
            "mesh " + (dir / "lines.obj") + " has no triangles");
}

TEST(MeshIo, ColladaWithDanglingReferencesOrGarbageIndicesIsRefusedBeforeAssimp) {
  // assimp 5.2 loops for minutes on both (found by fuzz/ mesh_dae).
  TempDir dir;
  const std::string good = test::ReadText(test::SourceDir() + "/fuzz/seeds/mesh_dae/triangle.dae");
  const auto error = [&](const std::string& from, const std::string& to) {
    std::string text = good;
    text.replace(text.find(from), from.size(), to);
    test::WriteText(dir / "m.dae", text);
    return test::ErrorOf([&] { LoadMesh(dir / "m.dae"); });
  };
  EXPECT_EQ(error("source=\"#tri-pos-array\"", "source=\"#tri-pms-array\""),
            "cannot read mesh " + (dir / "m.dae") +
                ":10: <accessor source=\"#tri-pms-array\"> names no element of the file");
  EXPECT_EQ(error("<p>0 2 1", "<p>0 2 x1 1"),
            "cannot read mesh " + (dir / "m.dae") + ":18: <p> holds something other than numbers");
  // assimp reads through a null pointer, or allocates gigabytes, on these (fuzz/ mesh_dae).
  const std::string at = "cannot read mesh " + (dir / "m.dae");
  EXPECT_EQ(error("count=\"12\">", ">"), at + ":8: <float_array> has no count attribute");
  EXPECT_EQ(error("count=\"12\">", "count=\"03\">"),
            at + ":8: <float_array count=\"03\"> holds 12 values");
  EXPECT_EQ(error("count=\"12\">", "count=\"-12\">"),
            at + ":8: <float_array count=\"-12\">: expected a non-negative integer");
  EXPECT_EQ(
      error("count=\"4\" stride=\"3\"", "count=\"5\" stride=\"3\""),
      at + ":10: <accessor> reads 5 x 3 values from offset 0 of <#tri-pos-array>, which holds 12");
  EXPECT_EQ(error("count=\"4\" stride=\"3\"", "count=\"4\" stride=\"2\""),
            at + ":10: <accessor> has 3 <param>s but a stride of 2");
  EXPECT_EQ(error("count=\"4\" stride=\"3\"", "count=\"4\" stride=\"0\""),
            at + ":10: <accessor stride=\"0\">: expected a positive integer");
  EXPECT_EQ(error("<p>0 2 1 0 1 3 0 3 2 1 2 3</p>", ""),
            at + ":16: <triangles count=\"4\"> has no <p> index list");
  EXPECT_EQ(error("<library_geometries>", "\x11<library_geometries>"),
            at + ":4: control character 0x11 (XML does not allow it)");
  EXPECT_EQ(error("name=\"tri\"", "name=\"\xff\""),
            at + ":5: byte 0xff is not UTF-8 (armsight reads XML as UTF-8)");
  EXPECT_EQ(error("<COLLADA ", "<x/><COLLADA "),
            at + ":2: expected root element <COLLADA>, got <x>");
  test::WriteText(dir / "m.dae", good);
  EXPECT_EQ(LoadMesh(dir / "m.dae").triangles.size(), 4u);
}

TEST(MeshIo, BundledMeshesAreClosedAndOutward) {
  const RobotModel robot = LoadRobot(test::BundledRobot());
  int meshes = 0;
  for (const auto& link : robot.links) {
    if (link.visual.empty()) continue;
    ++meshes;
    EXPECT_TRUE(IsClosedAndConsistent(link.visual)) << link.name;
    EXPECT_GT(SignedVolume(link.visual), 0) << link.name;
    // Links are unions of overlapping closed shells: each shell closed, with outward normals
    // (for a closed, consistently oriented shell: positive signed volume).
    const std::vector<Mesh> shells = SplitShells(link.visual);
    EXPECT_GE(shells.size(), 1u);
    for (size_t s = 0; s < shells.size(); ++s) {
      EXPECT_TRUE(IsClosedAndConsistent(shells[s])) << link.name << " shell " << s;
      EXPECT_GT(SignedVolume(shells[s]), 0) << link.name << " shell " << s;
    }
  }
  EXPECT_EQ(meshes, 7);
  // Real size: the base about 0.30 x 0.18 x 0.17 m.
  const Eigen::Vector3d base = Bounds(robot.links[robot.LinkIndex("base_link")].visual).sizes();
  EXPECT_NEAR(base.x(), 0.30, 0.01);
  EXPECT_NEAR(base.y(), 0.18, 0.01);
  EXPECT_NEAR(base.z(), 0.17, 0.01);
}

}  // namespace
}  // namespace armsight
