// A small command-line parser: positional words, --key value and --flag.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "bodynav/common/result.h"

namespace bodynav::app {

class Args {
 public:
  // `flags` take no value; every other --key takes one. Unknown keys are an error.
  static Result<Args> parse(int argc, char** argv, int first, const std::set<std::string>& keys,
                            const std::set<std::string>& flags);
  bool has(const std::string& k) const { return values_.count(k) || flags_.count(k); }
  std::string get(const std::string& k, const std::string& fallback = "") const;
  const std::vector<std::string>& positional() const { return positional_; }

 private:
  std::map<std::string, std::string> values_;
  std::set<std::string> flags_;
  std::vector<std::string> positional_;
};

// Prints "bodynav: MESSAGE" as one line on stderr and returns the exit code 1.
int fail(const std::string& message);

Result<long> parseInteger(const std::string& what, const std::string& s, long min, long max);
Result<double> parseNumber(const std::string& what, const std::string& s, double min, double max);

}  // namespace bodynav::app
