#include "bodynav/common/config_reader.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

namespace bodynav::config {

struct Reader::State {
  YAML::Node node;
  std::string path;
  std::set<std::string> used;
  std::vector<std::shared_ptr<State>> children;
};

namespace {

std::string fmt(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

std::string describe(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a map";
  return "nothing";
}

}  // namespace

Reader::Reader(std::shared_ptr<const std::string> file, std::shared_ptr<State> state)
    : file_(std::move(file)), st_(std::move(state)) {}

Reader Reader::fromFile(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw ConfigError(path + ": cannot open file");
  } catch (const YAML::Exception& e) {
    throw ConfigError(path + ":" + std::to_string(e.mark.line + 1) +
                      ": YAML syntax error: " + e.msg);
  }
  if (!root.IsMap()) throw ConfigError(path + ":1: expected a map of keys at the top level");
  auto st = std::make_shared<State>();
  st->node = root;
  return Reader(std::make_shared<const std::string>(path), st);
}

Reader Reader::fromString(const std::string& text, const std::string& name) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(name + ":" + std::to_string(e.mark.line + 1) +
                      ": YAML syntax error: " + e.msg);
  }
  if (!root.IsMap()) throw ConfigError(name + ":1: expected a map of keys at the top level");
  auto st = std::make_shared<State>();
  st->node = root;
  return Reader(std::make_shared<const std::string>(name), st);
}

const std::string& Reader::path() const {
  return st_->path;
}

int Reader::line() const {
  return st_->node.Mark().line >= 0 ? st_->node.Mark().line + 1 : 1;
}

bool Reader::has(const std::string& key) const {
  return st_->node.IsMap() && st_->node[key].IsDefined() && !st_->node[key].IsNull();
}
bool Reader::hasList(const std::string& key) const {
  return st_->node.IsMap() && st_->node[key].IsSequence();
}
bool Reader::isMap() const {
  return st_->node.IsMap();
}
bool Reader::isSequence() const {
  return st_->node.IsSequence();
}
bool Reader::isScalar() const {
  return st_->node.IsScalar();
}
size_t Reader::size() const {
  return st_->node.IsSequence() ? st_->node.size() : 0;
}

std::string Reader::keyPath(const std::string& key) const {
  if (st_->path.empty()) return key;
  if (!key.empty() && key[0] == '[') return st_->path + key;
  return key.empty() ? st_->path : st_->path + "." + key;
}

void Reader::fail(const std::string& key, const std::string& what) const {
  int ln = line();
  if (!key.empty() && st_->node.IsMap() && st_->node[key].IsDefined()) {
    const auto m = st_->node[key].Mark();
    if (m.line >= 0) ln = m.line + 1;
  }
  throw ConfigError(*file_ + ":" + std::to_string(ln) + ": " + keyPath(key) + ": " + what);
}

YAML::Node Reader::get(const std::string& key) const {
  if (!st_->node.IsMap()) fail("", "expected a map, found " + describe(st_->node));
  st_->used.insert(key);
  return st_->node[key];
}

double Reader::number(const std::string& key, double min, double max) {
  if (!has(key))
    fail(key, "missing (a number in [" + fmt(min) + ", " + fmt(max) + "] is required)");
  return number(key, min, max, 0.0);
}

double Reader::number(const std::string& key, double min, double max, double fallback) {
  YAML::Node n = get(key);
  if (!n.IsDefined() || n.IsNull()) return fallback;
  double v = 0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v))
    fail(key, describe(n) + " is not a number (expected a number in [" + fmt(min) + ", " +
                  fmt(max) + "])");
  if (v < min || v > max)
    fail(key, fmt(v) + " is out of range [" + fmt(min) + ", " + fmt(max) + "]");
  return v;
}

long Reader::integer(const std::string& key, long min, long max) {
  if (!has(key))
    fail(key, "missing (an integer in [" + std::to_string(min) + ", " + std::to_string(max) +
                  "] is required)");
  return integer(key, min, max, 0);
}

long Reader::integer(const std::string& key, long min, long max, long fallback) {
  YAML::Node n = get(key);
  if (!n.IsDefined() || n.IsNull()) return fallback;
  long v = 0;
  if (!n.IsScalar() || !YAML::convert<long>::decode(n, v))
    fail(key, describe(n) + " is not an integer (expected an integer in [" + std::to_string(min) +
                  ", " + std::to_string(max) + "])");
  if (v < min || v > max)
    fail(key, std::to_string(v) + " is out of range [" + std::to_string(min) + ", " +
                  std::to_string(max) + "]");
  return v;
}

bool Reader::boolean(const std::string& key) {
  if (!has(key)) fail(key, "missing (true or false is required)");
  return boolean(key, false);
}

bool Reader::boolean(const std::string& key, bool fallback) {
  YAML::Node n = get(key);
  if (!n.IsDefined() || n.IsNull()) return fallback;
  bool v = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v))
    fail(key, describe(n) + " is not a boolean (expected true or false)");
  return v;
}

std::string Reader::string(const std::string& key) {
  if (!has(key)) fail(key, "missing (a string is required)");
  return string(key, "");
}

std::string Reader::string(const std::string& key, const std::string& fallback) {
  YAML::Node n = get(key);
  if (!n.IsDefined() || n.IsNull()) return fallback;
  if (!n.IsScalar()) fail(key, describe(n) + " is not a string");
  return n.Scalar();
}

static std::string joinChoices(const std::vector<std::string>& allowed) {
  std::string s;
  for (const auto& a : allowed) s += (s.empty() ? "" : ", ") + a;
  return s;
}

// YAML reads `backend: null` as a null value; where "null" is one of the choices, it means that.
static bool nullChoice(const YAML::Node& n, const std::vector<std::string>& allowed) {
  return n.IsDefined() && n.IsNull() &&
         std::find(allowed.begin(), allowed.end(), "null") != allowed.end();
}

std::string Reader::choice(const std::string& key, const std::vector<std::string>& allowed) {
  if (st_->node.IsMap() && nullChoice(st_->node[key], allowed)) {
    st_->used.insert(key);
    return "null";
  }
  if (!has(key)) fail(key, "missing (one of: " + joinChoices(allowed) + ")");
  return choice(key, allowed, allowed.front());
}

std::string Reader::choice(const std::string& key, const std::vector<std::string>& allowed,
                           const std::string& fallback) {
  if (st_->node.IsMap() && nullChoice(st_->node[key], allowed)) {
    st_->used.insert(key);
    return "null";
  }
  std::string v = string(key, fallback);
  for (const auto& a : allowed)
    if (a == v) return v;
  fail(key, "'" + v + "' is not one of: " + joinChoices(allowed));
}

std::vector<double> Reader::numbers(const std::string& key, size_t count, double min, double max) {
  YAML::Node n = get(key);
  if (!n.IsDefined() || n.IsNull())
    fail(key, "missing (a list of " + std::to_string(count) + " numbers is required)");
  if (!n.IsSequence() || n.size() != count)
    fail(key, describe(n) + " is not a list of " + std::to_string(count) + " numbers");
  std::vector<double> out;
  for (size_t i = 0; i < count; ++i) {
    double v = 0;
    if (!n[i].IsScalar() || !YAML::convert<double>::decode(n[i], v) || !std::isfinite(v))
      fail(key, "element " + std::to_string(i) + " (" + describe(n[i]) + ") is not a number");
    if (v < min || v > max)
      fail(key, "element " + std::to_string(i) + " = " + fmt(v) + " is out of range [" + fmt(min) +
                    ", " + fmt(max) + "]");
    out.push_back(v);
  }
  return out;
}

Reader Reader::makeChild(const YAML::Node& n, const std::string& path) const {
  auto st = std::make_shared<State>();
  st->node = n;
  st->path = path;
  st_->children.push_back(st);
  return Reader(file_, st);
}

Reader Reader::child(const std::string& key) {
  YAML::Node n = get(key);
  if (!n.IsDefined() || n.IsNull()) fail(key, "missing (a section is required)");
  if (!n.IsMap() && !n.IsSequence()) fail(key, describe(n) + " is not a section (map or list)");
  return makeChild(n, keyPath(key));
}

std::optional<Reader> Reader::optionalChild(const std::string& key) {
  YAML::Node n = get(key);
  if (!n.IsDefined() || n.IsNull()) return std::nullopt;
  if (!n.IsMap() && !n.IsSequence()) fail(key, describe(n) + " is not a section (map or list)");
  return makeChild(n, keyPath(key));
}

std::vector<Reader> Reader::sequence(const std::string& key) {
  YAML::Node n = get(key);
  if (!n.IsDefined() || n.IsNull()) fail(key, "missing (a list is required)");
  if (!n.IsSequence()) fail(key, describe(n) + " is not a list");
  std::vector<Reader> out;
  for (size_t i = 0; i < n.size(); ++i)
    out.push_back(makeChild(n[i], keyPath(key) + "[" + std::to_string(i) + "]"));
  return out;
}

std::vector<std::string> Reader::keys() const {
  std::vector<std::string> out;
  if (!st_->node.IsMap()) return out;
  for (auto it = st_->node.begin(); it != st_->node.end(); ++it)
    out.push_back(it->first.as<std::string>());
  return out;
}

Reader Reader::element(size_t index) {
  if (!st_->node.IsSequence() || index >= st_->node.size())
    fail("", "has no element " + std::to_string(index));
  return makeChild(st_->node[index], st_->path + "[" + std::to_string(index) + "]");
}

double Reader::asNumber(double min, double max) const {
  double v = 0;
  if (!st_->node.IsScalar() || !YAML::convert<double>::decode(st_->node, v) || !std::isfinite(v))
    fail("", describe(st_->node) + " is not a number");
  if (v < min || v > max)
    fail("", fmt(v) + " is out of range [" + fmt(min) + ", " + fmt(max) + "]");
  return v;
}

std::string Reader::asString() const {
  if (!st_->node.IsScalar()) fail("", describe(st_->node) + " is not a string");
  return st_->node.Scalar();
}

void Reader::finish() {
  if (st_->node.IsMap()) {
    for (auto it = st_->node.begin(); it != st_->node.end(); ++it) {
      const std::string k = it->first.as<std::string>();
      if (!st_->used.count(k)) {
        std::string known;
        for (const auto& u : st_->used) known += (known.empty() ? "" : ", ") + u;
        const int ln = it->first.Mark().line + 1;
        throw ConfigError(*file_ + ":" + std::to_string(ln) + ": " + keyPath(k) +
                          ": unknown key (known here: " + known + ")");
      }
    }
  }
  for (auto& c : st_->children) Reader(file_, c).finish();
}

}  // namespace bodynav::config
