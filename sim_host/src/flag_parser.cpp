#include "mppi_vs/sim/flag_parser.hpp"

#include <CLI/CLI.hpp>
#include <stdexcept>

namespace mppi_vs::sim {

namespace {

// Thrown by a handler through CLI11's parse: the message for the user.
struct FlagError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
struct HelpAsked {};  // thrown by -h / --help

std::function<void(const FlagValues&)> throwing(FlagHandler handle) {
  return [handle = std::move(handle)](const FlagValues& v) {
    const std::string err = handle(v);
    if (!err.empty()) throw FlagError(err);
  };
}

}  // namespace

FlagParser::FlagParser() : app_(std::make_unique<CLI::App>()) {
  app_->set_help_flag();  // ours: the programs print their own help
  app_->allow_extras();   // unknown words stay in remaining(), for our message
  app_->add_flag_callback("-h,--help", [] { throw HelpAsked{}; })->trigger_on_parse();
}

FlagParser::~FlagParser() = default;

void FlagParser::add_valued(const std::string& name, int count, FlagHandler handle) {
  app_->add_option_function<FlagValues>(name, throwing(std::move(handle)))
      ->expected(0, count)
      ->allow_extra_args(false)
      ->trigger_on_parse();
}

void FlagParser::add_one_word(const std::string& name, FlagHandler handle) {
  app_->add_option_function<FlagValues>(name, throwing(std::move(handle)))
      ->expected(1)
      ->allow_extra_args(false)
      ->trigger_on_parse();
}

void FlagParser::add_switch(const std::string& name, std::function<void()> on) {
  app_->add_flag_callback(name, std::move(on))->trigger_on_parse();
}

void FlagParser::add_positionals(std::vector<std::string>& out) { app_->add_option("words", out); }

CliParse FlagParser::parse(const FlagValues& args, std::string& err) {
  FlagValues reversed(args.rbegin(), args.rend());  // CLI11 takes them last first
  // CLI11 takes "-<digit>..." for a value but "-.5" for a short flag '.':
  // written "-0.5", it is the same number, and a value.
  for (std::string& a : reversed)
    if (a.size() > 2 && a[0] == '-' && a[1] == '.' && a[2] >= '0' && a[2] <= '9') a.insert(1, "0");
  try {
    app_->parse(reversed);
  } catch (const HelpAsked&) {
    return CliParse::kHelp;
  } catch (const FlagError& e) {
    err = e.what();
    return CliParse::kError;
  } catch (const CLI::ArgumentMismatch& e) {  // an add_one_word flag at the end
    const std::string what = e.what();
    err = what.substr(0, what.find(':')) + " expects a value";
    return CliParse::kError;
  } catch (const CLI::ParseError& e) {
    err = e.what();
    return CliParse::kError;
  }
  const FlagValues rest = app_->remaining();
  if (!rest.empty()) return err = "unknown argument '" + rest.front() + "'", CliParse::kError;
  return CliParse::kOk;
}

}  // namespace mppi_vs::sim
