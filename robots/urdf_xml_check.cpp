#include "robots/urdf_xml_check.hpp"

#include "robots/xml_text.hpp"

#include <tinyxml.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <set>
#include <utility>
#include <vector>
#include <sstream>
#include <stdexcept>

namespace armsight::urdf_xml {

void Fail(const std::string& source, int line, const std::string& what) {
  std::ostringstream msg;
  msg << source;
  if (line > 0) msg << ':' << line;
  msg << ": " << what;
  throw std::runtime_error(msg.str());
}

namespace {

/// Checks that attribute `attr` of `e`, when present, holds `count` finite numbers
/// (urdfdom logs an error for one that is not a number and drops the element: a link would
/// silently lose its mass or its geometry).
void CheckNumbers(const std::string& source, const TiXmlElement* e, const char* attr, size_t count,
                  const std::string& where) {
  if (e == nullptr) return;
  const char* text = e->Attribute(attr);
  if (text == nullptr) return;
  std::istringstream words(text);
  std::vector<std::string> tokens;
  for (std::string w; words >> w;) tokens.push_back(w);
  const std::string what = where + " <" + e->ValueStr() + " " + attr + "=\"" + text + "\">";
  if (tokens.size() != count) {
    Fail(source, e->Row(),
         what + ": expected " + std::to_string(count) + (count == 1 ? " number" : " numbers") +
             ", got " + std::to_string(tokens.size()));
  }
  for (const std::string& t : tokens) {
    char* end = nullptr;
    const double v = std::strtod(t.c_str(), &end);
    if (end == t.c_str() || *end != '\0')
      Fail(source, e->Row(), what + ": '" + t + "' is not a number");
    if (!std::isfinite(v)) Fail(source, e->Row(), what + ": expected finite numbers, got " + t);
  }
}

void CheckOrigin(const std::string& source, const TiXmlElement* parent, const std::string& where) {
  const TiXmlElement* o = parent->FirstChildElement("origin");
  CheckNumbers(source, o, "xyz", 3, where);
  CheckNumbers(source, o, "rpy", 3, where);
}

/// The numbers of a link's <inertial>, <visual> and <collision> elements.
void CheckLinkNumbers(const std::string& source, const TiXmlElement* link,
                      const std::string& where) {
  if (const TiXmlElement* in = link->FirstChildElement("inertial")) {
    const std::string w = where + " <inertial>";
    CheckOrigin(source, in, w);
    CheckNumbers(source, in->FirstChildElement("mass"), "value", 1, w);
    for (const char* a : {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"}) {
      CheckNumbers(source, in->FirstChildElement("inertia"), a, 1, w);
    }
  }
  for (const char* tag : {"visual", "collision"}) {
    for (const TiXmlElement* v = link->FirstChildElement(tag); v; v = v->NextSiblingElement(tag)) {
      const std::string w = where + " <" + tag + ">";
      CheckOrigin(source, v, w);
      const TiXmlElement* g = v->FirstChildElement("geometry");
      if (g == nullptr) continue;
      CheckNumbers(source, g->FirstChildElement("box"), "size", 3, w);
      CheckNumbers(source, g->FirstChildElement("cylinder"), "radius", 1, w);
      CheckNumbers(source, g->FirstChildElement("cylinder"), "length", 1, w);
      CheckNumbers(source, g->FirstChildElement("sphere"), "radius", 1, w);
      CheckNumbers(source, g->FirstChildElement("mesh"), "scale", 3, w);
    }
  }
}

void CheckJointNumbers(const std::string& source, const TiXmlElement* joint,
                       const std::string& where) {
  CheckOrigin(source, joint, where);
  CheckNumbers(source, joint->FirstChildElement("axis"), "xyz", 3, where);
  for (const char* a : {"lower", "upper", "effort", "velocity"}) {
    CheckNumbers(source, joint->FirstChildElement("limit"), a, 1, where);
  }
  for (const char* a : {"multiplier", "offset"})
    CheckNumbers(source, joint->FirstChildElement("mimic"), a, 1, where);
}

/// The joints must form a tree: following parents from any link ends at a root. urdfdom
/// does not check this before it links the links to each other, and a loop leaks them.
void CheckNoLoop(const std::string& source,
                 const std::map<std::string, std::pair<std::string, int>>& parent_of) {
  std::set<std::string> acyclic;  // links whose chain of parents ends at a root
  for (const auto& entry : parent_of) {
    std::vector<std::string> chain;
    std::set<std::string> seen;
    std::string link = entry.first;
    while (!acyclic.count(link)) {
      if (!seen.insert(link).second) {
        // `link` closes the loop; the chain runs from child to parent, the message the other way.
        std::string loop = link;
        for (auto l = chain.rbegin(); *l != link; ++l) loop += " -> " + *l;
        Fail(source, parent_of.at(link).second, "the joints form a loop: " + loop + " -> " + link);
      }
      chain.push_back(link);
      const auto up = parent_of.find(link);
      if (up == parent_of.end()) break;
      link = up->second.first;
    }
    acyclic.insert(chain.begin(), chain.end());
  }
}

}  // namespace

SourceMap ValidateXml(const std::string& xml, const std::string& source) {
  CheckXmlText(xml, source);
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error()) {
    Fail(source, doc.ErrorRow(),
         "malformed XML (column " + std::to_string(doc.ErrorCol()) + "): " + doc.ErrorDesc());
  }
  const TiXmlElement* robot = doc.RootElement();
  if (robot == nullptr || robot->ValueStr() != "robot") {
    Fail(source, robot ? robot->Row() : 0,
         std::string("expected root element <robot>, got <") + (robot ? robot->Value() : "") + ">");
  }
  SourceMap map;
  int order = 0;
  std::map<std::string, std::string> parent_joint;  // child link -> its joint
  std::map<std::string, std::pair<std::string, int>>
      parent_of;  // child link -> parent link, joint line
  for (const TiXmlElement* j = robot->FirstChildElement("joint"); j;
       j = j->NextSiblingElement("joint")) {
    const char* name = j->Attribute("name");
    if (name == nullptr) Fail(source, j->Row(), "<joint> has no name attribute");
    const char* type = j->Attribute("type");
    const std::string where = "joint '" + std::string(name) + "'";
    if (type == nullptr) Fail(source, j->Row(), where + " has no type attribute");
    const std::string t = type;
    if (t == "floating" || t == "planar") {
      Fail(source, j->Row(),
           where + ": unsupported joint type '" + t +
               "' (armsight supports revolute, continuous, prismatic, fixed)");
    }
    if (t != "revolute" && t != "continuous" && t != "prismatic" && t != "fixed") {
      Fail(source, j->Row(),
           where + ": unknown joint type '" + t +
               "'; expected revolute, continuous, prismatic or fixed");
    }
    if ((t == "revolute" || t == "prismatic") && j->FirstChildElement("limit") == nullptr) {
      Fail(source, j->Row(), where + " (" + t + ") has no <limit> element");
    }
    CheckJointNumbers(source, j, where);
    map.joint_line[name] = j->Row();
    map.joint_order[name] = order++;
    const TiXmlElement* parent = j->FirstChildElement("parent");
    const TiXmlElement* child = j->FirstChildElement("child");
    const char* parent_link = parent ? parent->Attribute("link") : nullptr;
    const char* child_link = child ? child->Attribute("link") : nullptr;
    if (parent_link == nullptr) Fail(source, j->Row(), where + " has no <parent link=\"...\"/>");
    if (child_link == nullptr) Fail(source, j->Row(), where + " has no <child link=\"...\"/>");
    if (std::string(parent_link) == child_link) {
      Fail(source, j->Row(), where + " has link '" + parent_link + "' as both parent and child");
    }
    if (const auto [it, fresh] = parent_joint.emplace(child_link, name); !fresh) {
      Fail(
          source, j->Row(),
          where + ": link '" + child_link + "' is already the child of joint '" + it->second + "'");
    }
    parent_of[child_link] = {parent_link, j->Row()};
  }
  CheckNoLoop(source, parent_of);
  for (const TiXmlElement* l = robot->FirstChildElement("link"); l;
       l = l->NextSiblingElement("link")) {
    const char* name = l->Attribute("name");
    if (name == nullptr) Fail(source, l->Row(), "<link> has no name attribute");
    map.link_line[name] = l->Row();
    CheckLinkNumbers(source, l, "link '" + std::string(name) + "'");
    for (const char* tag : {"visual", "collision"}) {
      auto& lines = std::string(tag) == "visual" ? map.visual_mesh_lines[name]
                                                 : map.collision_mesh_lines[name];
      for (const TiXmlElement* v = l->FirstChildElement(tag); v; v = v->NextSiblingElement(tag)) {
        const TiXmlElement* g = v->FirstChildElement("geometry");
        const TiXmlElement* m = g ? g->FirstChildElement("mesh") : nullptr;
        lines.push_back(m ? m->Row() : v->Row());
      }
    }
  }
  return map;
}

}  // namespace armsight::urdf_xml
