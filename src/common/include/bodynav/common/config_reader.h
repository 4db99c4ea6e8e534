// Strict YAML reading for board, tuning and world files.
//
// Every value is read through a Reader that knows the file and the key path. Reading a key marks it
// used; finish() rejects any key that was never read (an unknown key is a typo, never ignored).
// Every failure names file, line, key and what was allowed, e.g.
//   board/sim.yaml:12: cameras[2].hfov_deg: 250 is out of range [20, 200]
#pragma once

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "bodynav/common/result.h"

namespace YAML {
class Node;
}

namespace bodynav::config {

// Thrown inside the loaders only; the public load functions turn it into a Result.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Reader {
 public:
  // Parses a file. Throws ConfigError on a syntax error (with line) or a missing file.
  static Reader fromFile(const std::string& path);
  static Reader fromString(const std::string& text, const std::string& name);

  const std::string& file() const { return *file_; }
  const std::string& path() const;
  int line() const;  // 1-based line of this node

  bool has(const std::string& key) const;
  bool hasList(const std::string& key) const;  // present and a sequence
  bool isMap() const;
  bool isSequence() const;
  bool isScalar() const;
  size_t size() const;  // sequence length

  // Required values.
  double number(const std::string& key, double min, double max);
  long integer(const std::string& key, long min, long max);
  bool boolean(const std::string& key);
  std::string string(const std::string& key);
  std::string choice(const std::string& key, const std::vector<std::string>& allowed);
  // Optional values with defaults (the range is still checked when present).
  double number(const std::string& key, double min, double max, double fallback);
  long integer(const std::string& key, long min, long max, long fallback);
  bool boolean(const std::string& key, bool fallback);
  std::string string(const std::string& key, const std::string& fallback);
  std::string choice(const std::string& key, const std::vector<std::string>& allowed,
                     const std::string& fallback);
  // A fixed-length list of numbers, e.g. a point [x, y].
  std::vector<double> numbers(const std::string& key, size_t count, double min, double max);

  Reader child(const std::string& key);  // required map or sequence
  std::optional<Reader> optionalChild(const std::string& key);
  std::vector<Reader> sequence(const std::string& key);  // required sequence, elements as readers
  std::vector<std::string> keys() const;                 // map keys (marks nothing)
  Reader element(size_t index);                          // sequence element

  // The scalar value of this node itself (for sequences of scalars).
  double asNumber(double min, double max) const;
  std::string asString() const;

  // Rejects keys of this map that were never read; recursive over the children handed out.
  void finish();

  [[noreturn]] void fail(const std::string& key, const std::string& what) const;

 private:
  struct State;
  Reader(std::shared_ptr<const std::string> file, std::shared_ptr<State> state);
  Reader makeChild(const YAML::Node& n, const std::string& path) const;
  YAML::Node get(const std::string& key) const;
  std::string keyPath(const std::string& key) const;

  std::shared_ptr<const std::string> file_;
  std::shared_ptr<State> st_;
};

}  // namespace bodynav::config
