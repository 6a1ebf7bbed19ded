#pragma once
// A command line read against a CommandSpec: positional arguments and options checked (all
// there, values of their kind), then read by the option's long name.

#include <QCommandLineParser>
#include <QStringList>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <vector>

#include "cli/CommandSpec.h"
#include "headset/common/Error.h"

namespace plumb::cli {

/// Something wrong with the command line itself (exit code 1). `what()` names the option.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Runs `parse` (which throws plumb::Error on a value it refuses) and turns its error into a
/// UsageError: for values whose rules live in app/core (a building kind, a parameter's range).
template <typename Parse>
auto asUsage(Parse parse) -> decltype(parse()) {
  try {
    return parse();
  } catch (const Error& error) {
    if (error.code() != ErrorCode::InvalidArgument) throw;
    throw UsageError(error.detail());
  }
}

class Arguments {
 public:
  /// Throws UsageError. `arguments` follow the command's name.
  Arguments(const CommandSpec& spec, const QStringList& arguments);

  bool helpRequested() const { return help_; }
  const QStringList& positionals() const { return positionals_; }
  const QString& positional(int index) const { return positionals_[index]; }

  bool isSet(const QString& name) const;
  /// The value, or the default where the option is not given.
  QString text(const QString& name) const;
  double number(const QString& name) const;
  int integer(const QString& name) const;
  std::uint64_t count(const QString& name) const;
  /// `size` comma-separated numbers ("--at 1,2,3"); throws UsageError otherwise.
  std::vector<double> numbers(const QString& name, int size) const;

 private:
  void check() const;
  void checkValue(const OptionSpec& option) const;
  void checkAlternatives() const;

  const CommandSpec& spec_;
  std::unique_ptr<QCommandLineParser> parser_;
  QStringList positionals_;
  bool help_ = false;
};

}  // namespace plumb::cli
