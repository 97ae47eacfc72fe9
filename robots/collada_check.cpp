#include "robots/collada_check.hpp"

#include "robots/xml_text.hpp"

#include <tinyxml.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

namespace armsight::collada {
namespace {

[[noreturn]] void Fail(const std::string& path, int line, const std::string& what) {
  std::string msg = "cannot read mesh " + path;
  if (line > 0) msg += ":" + std::to_string(line);
  throw std::runtime_error(msg + ": " + what);
}

std::string Describe(const TiXmlElement* e, const char* attr) {
  const char* value = e->Attribute(attr);
  return "<" + e->ValueStr() + " " + attr + "=\"" + (value ? value : "") + "\">";
}

/// A non-negative integer written in decimal digits only; false for anything else.
bool ParseCount(const char* text, std::uint64_t& out) {
  if (text == nullptr || *text == '\0') return false;
  out = 0;
  for (const char* c = text; *c; ++c) {
    if (*c < '0' || *c > '9') return false;
    if (out > (UINT64_MAX - 9) / 10) return false;
    out = out * 10 + static_cast<std::uint64_t>(*c - '0');
  }
  return true;
}

std::vector<std::string> Words(const TiXmlElement* e) {
  std::vector<std::string> words;
  if (const char* text = e->GetText()) {
    std::istringstream in(text);
    for (std::string w; in >> w;) words.push_back(std::move(w));
  }
  return words;
}

bool IsNumber(const std::string& w) {
  char* end = nullptr;
  std::strtod(w.c_str(), &end);
  return end != w.c_str() && *end == '\0';
}

bool IsArray(const std::string& tag) {
  return tag == "float_array" || tag == "int_array" || tag == "Name_array" ||
         tag == "IDREF_array" || tag == "bool_array";
}

bool IsPrimitive(const std::string& tag) {
  return tag == "triangles" || tag == "polylist" || tag == "polygons" || tag == "lines" ||
         tag == "linestrips" || tag == "trifans" || tag == "tristrips";
}

bool IsNumberList(const std::string& tag) {
  return tag == "p" || tag == "vcount" || tag == "v" || tag == "float_array" || tag == "int_array";
}

}  // namespace

// Long (over ~80 lines) on purpose: checks the document's elements in file order, each naming what
// it found.
void Check(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) Fail(path, 0, "cannot open the file");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  CheckXmlText(text, "cannot read mesh " + path);

  TiXmlDocument doc;
  doc.Parse(text.c_str());
  if (doc.Error()) {
    Fail(path, 0,
         "malformed XML (line " + std::to_string(doc.ErrorRow()) + "): " + doc.ErrorDesc());
  }
  const TiXmlElement* root = doc.RootElement();
  if (root == nullptr || root->ValueStr() != "COLLADA") {
    Fail(path, root ? root->Row() : 0,
         std::string("expected root element <COLLADA>, got <") + (root ? root->Value() : "") + ">");
  }

  std::set<std::string> ids;
  std::map<std::string, std::uint64_t> array_size;  // id -> number of values
  std::vector<std::pair<const TiXmlElement*, const char*>> refs;
  std::vector<const TiXmlElement*> accessors;
  std::vector<const TiXmlElement*> pending = {root};
  while (!pending.empty()) {
    const TiXmlElement* e = pending.back();
    pending.pop_back();
    const char* id = e->Attribute("id");
    if (id != nullptr) ids.insert(id);
    const std::string& tag = e->ValueStr();
    if (IsNumberList(tag)) {
      for (const std::string& w : Words(e)) {
        if (!IsNumber(w)) Fail(path, e->Row(), "<" + tag + "> holds something other than numbers");
      }
    }
    if (IsArray(tag)) {
      std::uint64_t count = 0;
      if (e->Attribute("count") == nullptr)
        Fail(path, e->Row(), "<" + tag + "> has no count attribute");
      if (!ParseCount(e->Attribute("count"), count)) {
        Fail(path, e->Row(), Describe(e, "count") + ": expected a non-negative integer");
      }
      const std::size_t held = Words(e).size();
      if (count != held) {
        Fail(path, e->Row(), Describe(e, "count") + " holds " + std::to_string(held) + " values");
      }
      if (id != nullptr) array_size[id] = count;
    }
    if (IsPrimitive(tag) && e->Attribute("count")) {
      // assimp 5.2 aborts on primitives with a count and no index list.
      std::uint64_t count = 0;
      if (!ParseCount(e->Attribute("count"), count)) {
        Fail(path, e->Row(), Describe(e, "count") + ": expected a non-negative integer");
      }
      if (count > 0 && e->FirstChildElement("p") == nullptr) {
        Fail(path, e->Row(),
             "<" + tag + " count=\"" + e->Attribute("count") + "\"> has no <p> index list");
      }
    }
    if (tag == "accessor") accessors.push_back(e);
    for (const char* attr : {"source", "url", "target"}) {
      if (const char* ref = e->Attribute(attr); ref != nullptr && ref[0] == '#')
        refs.emplace_back(e, attr);
    }
    for (const TiXmlElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement())
      pending.push_back(c);
  }

  for (const auto& [e, attr] : refs) {
    const std::string ref = e->Attribute(attr);
    // `target` may address a part of an element ("#node/transform.X").
    const std::string id =
        std::string(attr) == "target" ? ref.substr(1, ref.find_first_of("/.(") - 1) : ref.substr(1);
    if (!ids.count(id)) Fail(path, e->Row(), Describe(e, attr) + " names no element of the file");
  }

  // An accessor reads `count` elements of `stride` values from its array, starting at
  // `offset` (COLLADA 1.4.1 specification, <accessor>): all of them must lie inside it.
  for (const TiXmlElement* a : accessors) {
    std::uint64_t count = 0, stride = 1, offset = 0;
    if (!ParseCount(a->Attribute("count"), count)) {
      Fail(path, a->Row(), Describe(a, "count") + ": expected a non-negative integer");
    }
    if (a->Attribute("stride") && (!ParseCount(a->Attribute("stride"), stride) || stride == 0)) {
      Fail(path, a->Row(), Describe(a, "stride") + ": expected a positive integer");
    }
    if (a->Attribute("offset") && !ParseCount(a->Attribute("offset"), offset)) {
      Fail(path, a->Row(), Describe(a, "offset") + ": expected a non-negative integer");
    }
    std::uint64_t params = 0;
    for (const TiXmlElement* p = a->FirstChildElement("param"); p;
         p = p->NextSiblingElement("param"))
      ++params;
    if (params > stride) {
      Fail(path, a->Row(),
           "<accessor> has " + std::to_string(params) + " <param>s but a stride of " +
               std::to_string(stride));
    }
    const char* source = a->Attribute("source");
    if (source == nullptr || source[0] != '#')
      Fail(path, a->Row(), "<accessor> has no source=\"#id\"");
    const auto it = array_size.find(source + 1);
    if (it == array_size.end())
      Fail(path, a->Row(), Describe(a, "source") + " names no value array");
    const std::uint64_t size = it->second;
    if (offset > size || count > (size - offset) / stride) {
      Fail(path, a->Row(),
           "<accessor> reads " + std::to_string(count) + " x " + std::to_string(stride) +
               " values from offset " + std::to_string(offset) + " of <" + source +
               ">, which holds " + std::to_string(size));
    }
  }
}

}  // namespace armsight::collada
