// The host programs' command lines, on CLI11 (flag_parser.cpp is the one
// translation unit that includes it). Every flag runs its handler when it is
// read, in command-line order, so a later flag overrides an earlier one; the
// user sees the handler's own message, not CLI11's.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "mppi_vs/sim/cli.hpp"

namespace CLI {
class App;
}

namespace mppi_vs::sim {

using FlagValues = std::vector<std::string>;
/// A flag's handler: "" if its values are good, else the message.
using FlagHandler = std::function<std::string(const FlagValues&)>;

class FlagParser {
 public:
  FlagParser();
  ~FlagParser();
  FlagParser(const FlagParser&) = delete;
  FlagParser& operator=(const FlagParser&) = delete;

  /// A flag with up to `count` values. They stop at the next word that looks
  /// like a flag (a negative number does not, -.5 included), so that a
  /// missing value reaches the handler as fewer values, or as one empty value
  /// when there is none at all, and the user sees the handler's message.
  void add_valued(const std::string& name, int count, FlagHandler handle);
  /// A flag with one value, taken even if it starts with "--" (a list of
  /// flags: mppi_vs_campaign's --extra). Missing: "NAME expects a value".
  void add_one_word(const std::string& name, FlagHandler handle);
  /// A flag without a value.
  void add_switch(const std::string& name, std::function<void()> on);
  /// The words that are no flag's values go to out; without this they are
  /// unknown arguments.
  void add_positionals(std::vector<std::string>& out);

  /// Parses args (without the program name). kHelp for -h or --help; on
  /// kError, err is a handler's message or "unknown argument 'X'".
  CliParse parse(const FlagValues& args, std::string& err);

 private:
  std::unique_ptr<CLI::App> app_;
};

}  // namespace mppi_vs::sim
