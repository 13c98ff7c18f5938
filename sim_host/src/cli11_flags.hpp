// How the host programs use CLI11: every flag runs its handler when it is
// read, in command-line order (so a later flag overrides an earlier one), and
// the handler's own message, not CLI11's, is what the user sees.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "mppi_vs/sim/cli.hpp"

namespace mppi_vs::sim {

using FlagValues = std::vector<std::string>;

/// Thrown by a handler through CLI11's parse: the message for the user.
struct FlagError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
/// Thrown by -h / --help.
struct HelpAsked {};

/// An app whose --help throws HelpAsked and whose unknown arguments are left
/// in remaining() for the caller's message.
inline void prepare_app(CLI::App& app) {
  app.set_help_flag();
  app.allow_extras();
  app.add_flag_callback("-h,--help", [] { throw HelpAsked{}; })->trigger_on_parse();
}

/// A flag with up to `count` values. The values stop at the next word that
/// looks like a flag (a negative number does not), so a missing value reaches
/// the handler as fewer values, and its message. handle returns "" or that
/// message.
inline CLI::Option* add_valued_flag(CLI::App& app, const std::string& name, int count,
                                    std::function<std::string(const FlagValues&)> handle) {
  return app
      .add_option_function<FlagValues>(name,
                                       [handle](const FlagValues& v) {
                                         const std::string err = handle(v);
                                         if (!err.empty()) throw FlagError(err);
                                       })
      ->expected(0, count)
      ->allow_extra_args(false)
      ->trigger_on_parse();
}

/// A flag without a value.
inline CLI::Option* add_switch(CLI::App& app, const std::string& name, std::function<void()> on) {
  return app.add_flag_callback(name, std::move(on))->trigger_on_parse();
}

/// Parses args (without the program name); on kError, err says what is wrong:
/// a handler's message, or the first unknown argument.
inline CliParse parse_flags_with(CLI::App& app, const FlagValues& args, std::string& err) {
  FlagValues reversed(args.rbegin(), args.rend());  // CLI11 takes them last first
  try {
    app.parse(reversed);
  } catch (const HelpAsked&) {
    return CliParse::kHelp;
  } catch (const FlagError& e) {
    err = e.what();
    return CliParse::kError;
  } catch (const CLI::ArgumentMismatch& e) {  // a flag whose one value CLI11 takes itself, at the end
    const std::string what = e.what();
    err = what.substr(0, what.find(':')) + " expects a value";
    return CliParse::kError;
  } catch (const CLI::ParseError& e) {
    err = e.what();
    return CliParse::kError;
  }
  const FlagValues rest = app.remaining();
  if (!rest.empty()) return err = "unknown argument '" + rest.front() + "'", CliParse::kError;
  return CliParse::kOk;
}

}  // namespace mppi_vs::sim
