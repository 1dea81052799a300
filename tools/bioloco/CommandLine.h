#pragma once
/** @file Minimal parsing of `bioloco SUBCOMMAND POSITIONAL... --key value --flag` command lines. */
#include <map>
#include <set>
#include <string>
#include <vector>

#include "bioloco/io/InputError.h"

namespace bioloco::cli {

class CommandLine {
 public:
  /** Parses argv[first..]; `value_options` take a value, `flags` do not; anything else is an error. */
  CommandLine(int argc, char** argv, int first, const std::set<std::string>& value_options,
              const std::set<std::string>& flags);
  const std::vector<std::string>& positional() const { return positional_; }
  bool has(const std::string& option) const { return values_.count(option) || flags_.count(option); }
  std::string get(const std::string& option, const std::string& fallback) const;
  std::string require(const std::string& option) const;
  double getDouble(const std::string& option, double fallback) const;
  int getInt(const std::string& option, int fallback) const;

 private:
  std::vector<std::string> positional_;
  std::map<std::string, std::string> values_;
  std::set<std::string> flags_;
};

/** A subcommand: name, one-line help, and its entry point (returns the process exit status). */
struct Command {
  const char* name;
  const char* summary;
  int (*run)(int argc, char** argv);  // argv[0] is the subcommand name
};

int runMtuExperiment(int argc, char** argv);
int runMetabolics(int argc, char** argv);
int runSimulate(int argc, char** argv);
int runOptimize(int argc, char** argv);
int runValidate(int argc, char** argv);
int runRender(int argc, char** argv);
int runExport(int argc, char** argv);

}  // namespace bioloco::cli
