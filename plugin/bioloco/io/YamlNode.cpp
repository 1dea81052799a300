#include "bioloco/io/YamlNode.h"

#include <cstdio>
#include "bioloco/io/NameList.h"
#include "bioloco/io/EditDistance.h"
#include "bioloco/io/InputFile.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace bioloco {

struct YamlNode::Impl {
  YAML::Node node;
  std::string file;
  std::string path;
  YAML::Mark mark;  // of this node, or of its parent when the node is missing
};

namespace {

std::string formatMark(const std::string& file, const YAML::Mark& m) {
  std::ostringstream os;
  os << file;
  if (m.line >= 0) os << ':' << (m.line + 1) << ':' << (m.column + 1);
  return os.str();
}

std::string formatDouble(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}

}  // namespace

std::string Range::describe() const {
  std::ostringstream os;
  os << (min_exclusive ? "(" : "[") << min << ", " << max << "]";
  return os.str();
}

YamlNode::YamlNode(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
YamlNode::YamlNode(const YamlNode& o) : impl_(std::make_unique<Impl>(*o.impl_)) {}
YamlNode& YamlNode::operator=(const YamlNode& o) {
  if (this != &o) impl_ = std::make_unique<Impl>(*o.impl_);
  return *this;
}
YamlNode::~YamlNode() = default;

YamlNode YamlNode::loadString(const std::string& text, const std::string& source) {
  auto impl = std::make_unique<Impl>();
  impl->file = source;
  try {
    impl->node = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(formatMark(source, e.mark) + ": YAML syntax error: " + e.msg);
  }
  impl->mark = impl->node.Mark();
  if (impl->mark.line < 0) impl->mark = YAML::Mark();  // empty document
  return YamlNode(std::move(impl));
}

YamlNode YamlNode::loadFile(const std::string& path) {
  return loadString(readInputFile(path, InputFileKind::kYaml), path);
}

bool YamlNode::isMap() const { return impl_->node.IsMap(); }
bool YamlNode::isSequence() const { return impl_->node.IsSequence(); }
bool YamlNode::isScalar() const { return impl_->node.IsScalar(); }
std::size_t YamlNode::size() const { return impl_->node.size(); }
const std::string& YamlNode::path() const { return impl_->path; }
const std::string& YamlNode::file() const { return impl_->file; }
std::string YamlNode::location() const { return formatMark(impl_->file, impl_->mark); }

InputError YamlNode::error(const std::string& message) const {
  const std::string where = impl_->path.empty() ? "" : "key '" + impl_->path + "': ";
  return InputError(location() + ": " + where + message);
}

bool YamlNode::has(const std::string& key) const {
  return impl_->node.IsMap() && impl_->node[key].IsDefined();
}

std::vector<std::string> YamlNode::keys() const {
  std::vector<std::string> out;
  if (!impl_->node.IsMap()) return out;
  for (const auto& kv : impl_->node) out.push_back(kv.first.as<std::string>());
  return out;
}

YamlNode YamlNode::operator[](const std::string& key) const {
  if (!impl_->node.IsMap()) throw error("expected a map with key '" + key + "'");
  const YAML::Node child = impl_->node[key];
  if (!child.IsDefined()) throw error("missing required key '" + key + "'" + didYouMean(key, keys()));
  auto impl = std::make_unique<Impl>();
  impl->node = child;
  impl->file = impl_->file;
  impl->path = impl_->path.empty() ? key : impl_->path + "." + key;
  impl->mark = child.Mark().line >= 0 ? child.Mark() : impl_->mark;
  return YamlNode(std::move(impl));
}

YamlNode YamlNode::operator[](std::size_t index) const {
  if (!impl_->node.IsSequence()) throw error("expected a list");
  if (index >= impl_->node.size()) throw error("list has no element " + std::to_string(index));
  auto impl = std::make_unique<Impl>();
  impl->node = impl_->node[index];
  impl->file = impl_->file;
  impl->path = impl_->path + "[" + std::to_string(index) + "]";
  impl->mark = impl->node.Mark().line >= 0 ? impl->node.Mark() : impl_->mark;
  return YamlNode(std::move(impl));
}

YamlNode YamlNode::atPath(const std::string& dotted) const {
  YamlNode n = *this;
  std::size_t start = 0;
  while (start <= dotted.size()) {
    const std::size_t dot = dotted.find('.', start);
    const std::string seg = dotted.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (seg.empty()) throw error("bad parameter path '" + dotted + "'");
    if (n.isSequence()) {
      std::size_t pick = n.size();
      for (std::size_t i = 0; i < n.size() && pick == n.size(); ++i) {
        const YAML::Node e = n.impl_->node[i];
        for (const char* id : {"coordinate", "name"})
          if (e.IsMap() && e[id].IsDefined() && e[id].IsScalar() && e[id].Scalar() == seg) pick = i;
      }
      if (pick == n.size() && !seg.empty() && seg.find_first_not_of("0123456789") == std::string::npos)
        pick = std::stoul(seg);
      if (pick >= n.size())
        throw n.error("parameter path '" + dotted + "': no element with coordinate or name '" + seg + "'");
      n = n[pick];
    } else if (n.isMap()) {
      if (!n.has(seg)) throw n.error("parameter path '" + dotted + "': no key '" + seg + "'" + didYouMean(seg, n.keys()));
      n = n[seg];
    } else {
      throw n.error("parameter path '" + dotted + "': '" + seg + "' below a scalar");
    }
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return n;
}

void YamlNode::setScalarAtPath(const std::string& dotted, double value) {
  YamlNode n = atPath(dotted);
  if (!n.isScalar()) throw n.error("parameter path '" + dotted + "' is not a number");
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", value);
  n.impl_->node = std::string(buf);  // YAML::Node handles share the tree: this sets the scalar in place
}

std::string YamlNode::dump() const {
  YAML::Emitter out;
  out << impl_->node;
  return out.c_str();
}

void YamlNode::expectKeys(std::initializer_list<std::string> required, std::initializer_list<std::string> optional) const {
  expectKeys(std::vector<std::string>(required), std::vector<std::string>(optional));
}

void YamlNode::expectKeys(const std::vector<std::string>& required, const std::vector<std::string>& optional) const {
  if (!impl_->node.IsMap()) throw error("expected a map");
  std::vector<std::string> allowed = required;
  allowed.insert(allowed.end(), optional.begin(), optional.end());
  for (const auto& kv : impl_->node) {
    const std::string key = kv.first.as<std::string>();
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      const std::string where = formatMark(impl_->file, kv.first.Mark());
      const std::string full = impl_->path.empty() ? key : impl_->path + "." + key;
      throw InputError(where + ": key '" + full + "': unknown key" + didYouMean(key, allowed) +
                       "; allowed keys: " + joinNames(allowed));
    }
  }
  for (const auto& key : required)
    if (!impl_->node[key].IsDefined()) throw error("missing required key '" + key + "'" + didYouMean(key, keys()));
}

void YamlNode::expectFormat(const std::string& expected) const {
  const YamlNode format = (*this)["format"];
  if (format.asString() != expected)
    throw format.error("unsupported format '" + format.asString() + "' (expected " + expected + ")");
}

std::string YamlNode::asString() const {
  if (!impl_->node.IsScalar()) throw error("expected a single value (scalar)");
  return impl_->node.Scalar();
}

double YamlNode::asDouble(Range range) const {
  const std::string s = asString();
  double x = 0;
  std::size_t used = 0;
  try {
    x = std::stod(s, &used);
  } catch (...) {
    used = 0;
  }
  if (used == 0 || used != s.size()) throw error("expected a number, got '" + s + "'");
  if (!std::isfinite(x)) throw error("value must be finite, got '" + s + "'");
  if (!range.contains(x)) throw error("value " + formatDouble(x) + " outside the allowed range " + range.describe());
  return x;
}

int YamlNode::asInt(Range range) const {
  const std::string s = asString();
  std::size_t used = 0;
  long v = 0;
  try {
    v = std::stol(s, &used);
  } catch (...) {
    used = 0;
  }
  if (used == 0 || used != s.size()) throw error("expected an integer, got '" + s + "'");
  if (!range.contains(static_cast<double>(v)))
    throw error("value " + s + " outside the allowed range " + range.describe());
  return static_cast<int>(v);
}

bool YamlNode::asBool() const {
  const std::string s = asString();
  if (s == "true" || s == "True" || s == "yes" || s == "on") return true;
  if (s == "false" || s == "False" || s == "no" || s == "off") return false;
  throw error("expected true or false, got '" + s + "'");
}

std::vector<double> YamlNode::asDoubleVector(std::size_t n, Range range) const {
  if (!impl_->node.IsSequence()) throw error("expected a list of numbers");
  if (n != 0 && impl_->node.size() != n)
    throw error("expected " + std::to_string(n) + " numbers, got " + std::to_string(impl_->node.size()));
  std::vector<double> out;
  for (std::size_t i = 0; i < impl_->node.size(); ++i) out.push_back((*this)[i].asDouble(range));
  return out;
}

double YamlNode::getDouble(const std::string& key, Range range) const { return (*this)[key].asDouble(range); }
int YamlNode::getInt(const std::string& key, Range range) const { return (*this)[key].asInt(range); }
bool YamlNode::getBool(const std::string& key) const { return (*this)[key].asBool(); }
std::string YamlNode::getString(const std::string& key) const { return (*this)[key].asString(); }

std::string YamlNode::getChoice(const std::string& key, const std::vector<std::string>& allowed) const {
  const YamlNode n = (*this)[key];
  const std::string s = n.asString();
  if (std::find(allowed.begin(), allowed.end(), s) == allowed.end())
    throw n.error("unknown value '" + s + "'" + didYouMean(s, allowed) + "; allowed: " + joinNames(allowed));
  return s;
}

double YamlNode::getDouble(const std::string& key, double fallback, Range range) const {
  return has(key) ? getDouble(key, range) : fallback;
}
bool YamlNode::getBool(const std::string& key, bool fallback) const { return has(key) ? getBool(key) : fallback; }
std::string YamlNode::getString(const std::string& key, const std::string& fallback) const {
  return has(key) ? getString(key) : fallback;
}

}  // namespace bioloco
