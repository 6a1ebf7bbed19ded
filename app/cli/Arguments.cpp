#include "cli/Arguments.h"

#include <algorithm>
#include <cmath>

namespace plumb::cli {
namespace {

QString quoted(const QString& value) {
  return QStringLiteral("'%1'").arg(value);
}

UsageError missing(const OptionSpec& option) {
  return UsageError(
      ("missing " + option.shownName() + ' ' + option.valueName).trimmed().toStdString());
}

bool isWhole(double value) {
  return std::isfinite(value) && value == std::floor(value);
}

}  // namespace

Arguments::Arguments(const CommandSpec& spec, const QStringList& arguments)
    : spec_(spec), parser_(std::make_unique<QCommandLineParser>()) {
  for (const OptionSpec& o : spec.options)
    parser_->addOption(QCommandLineOption(o.names, o.help, o.valueName, o.fallback));
  parser_->addOption(QCommandLineOption({QStringLiteral("h"), QStringLiteral("help")},
                                        QStringLiteral("Show this help.")));
  if (!parser_->parse(QStringList{QStringLiteral("plumb ") + spec.name} + arguments))
    throw UsageError(parser_->errorText().toStdString());
  help_ = parser_->isSet(QStringLiteral("help"));
  positionals_ = parser_->positionalArguments();
  if (!help_) check();
}

void Arguments::check() const {
  const std::size_t given = std::size_t(positionals_.size());
  if (given < spec_.positionals.size())
    throw UsageError("missing " + spec_.positionals[given].name.toStdString());
  if (given > spec_.positionals.size())
    throw UsageError("unexpected argument " +
                     quoted(positionals_[int(spec_.positionals.size())]).toStdString());
  for (const OptionSpec& o : spec_.options) {
    if (o.required && !isSet(o.name())) throw missing(o);
    if (isSet(o.name())) checkValue(o);
  }
  checkAlternatives();
}

void Arguments::checkValue(const OptionSpec& option) const {
  const QString value = parser_->value(option.name());
  bool ok = true;
  const double v = value.toDouble(&ok);
  QString expected;
  if (option.kind == OptionKind::Number && !ok) expected = QStringLiteral("a number");
  if (option.kind == OptionKind::Integer && !(ok && isWhole(v)))
    expected = QStringLiteral("a whole number");
  if (!option.choices.isEmpty() && !option.choices.contains(value))
    expected = QStringLiteral("one of ") + option.choices.join(QStringLiteral(", "));
  if (!expected.isEmpty())
    throw UsageError(QStringLiteral("%1 expects %2, not %3")
                         .arg(option.shownName(), expected, quoted(value))
                         .toStdString());
}

void Arguments::checkAlternatives() const {
  if (spec_.alternatives.empty()) return;
  const QStringList* chosen = nullptr;
  for (const QStringList& set : spec_.alternatives) {
    if (std::none_of(set.begin(), set.end(), [&](const QString& n) { return isSet(n); })) continue;
    if (chosen) throw UsageError(("give only one of " + spec_.alternativesText()).toStdString());
    chosen = &set;
  }
  if (!chosen) throw UsageError(("missing " + spec_.alternativesText()).toStdString());
  for (const QString& n : *chosen)
    if (!isSet(n)) throw missing(*spec_.option(n));
}

bool Arguments::isSet(const QString& name) const {
  return parser_->isSet(name);
}

QString Arguments::text(const QString& name) const {
  return parser_->value(name);
}

double Arguments::number(const QString& name) const {
  return parser_->value(name).toDouble();
}

int Arguments::integer(const QString& name) const {
  return int(number(name));
}

std::uint64_t Arguments::count(const QString& name) const {
  return std::uint64_t(number(name));
}

std::vector<double> Arguments::numbers(const QString& name, int size) const {
  const QStringList parts = text(name).split(QLatin1Char(','));
  bool ok = parts.size() == size;
  std::vector<double> values;
  for (int k = 0; ok && k < size; ++k) values.push_back(parts[k].trimmed().toDouble(&ok));
  if (!ok) {
    const OptionSpec* o = spec_.option(name);
    throw UsageError(QStringLiteral("%1 takes %2 comma-separated numbers (%3), not %4")
                         .arg(o->shownName())
                         .arg(size)
                         .arg(o->valueName, quoted(text(name)))
                         .toStdString());
  }
  return values;
}

}  // namespace plumb::cli
