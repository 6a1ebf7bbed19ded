#include "cli/CommandSpec.h"

#include <algorithm>
#include <utility>

namespace plumb::cli {
namespace {

constexpr int kHelpColumn = 30;
constexpr int kLineWidth = 100;

bool inAlternative(const CommandSpec& command, const QString& name) {
  return std::any_of(command.alternatives.begin(), command.alternatives.end(),
                     [&](const QStringList& set) { return set.contains(name); });
}

OptionSpec valueOption(OptionKind kind, const QStringList& names, const QString& valueName,
                       const QString& help, const QString& fallback) {
  return OptionSpec{names, valueName, help, fallback, kind, false, {}};
}

}  // namespace

QString helpRow(const QString& label, const QString& description) {
  QStringList lines{QString()};
  for (const QString& word : description.split(QLatin1Char(' '), Qt::SkipEmptyParts)) {
    QString& line = lines.last();
    if (!line.isEmpty() && kHelpColumn + line.size() + 1 + word.size() > kLineWidth)
      lines << word;
    else
      line += (line.isEmpty() ? QString() : QStringLiteral(" ")) + word;
  }
  const QString indent(kHelpColumn, QLatin1Char(' '));
  const QString head = QStringLiteral("  ") + label;
  const QString start = head.size() + 1 > kHelpColumn ? head + QLatin1Char('\n') + indent
                                                      : head.leftJustified(kHelpColumn);
  return start + lines.join(QLatin1Char('\n') + indent) + QLatin1Char('\n');
}

QString OptionSpec::shownName() const {
  QStringList shown;
  for (const QString& n : names)
    shown << (n.size() == 1 ? QStringLiteral("-") : QStringLiteral("--")) + n;
  return shown.join(QLatin1Char('/'));
}

QString OptionSpec::usageText() const {
  const QString& first = names.first();
  const QString dashed = (first.size() == 1 ? QStringLiteral("-") : QStringLiteral("--")) + first;
  return valueName.isEmpty() ? dashed : dashed + QLatin1Char(' ') + valueName;
}

OptionSpec OptionSpec::require() const {
  OptionSpec copy = *this;
  copy.required = true;
  return copy;
}

OptionSpec OptionSpec::oneOf(const QStringList& values) const {
  OptionSpec copy = *this;
  copy.choices = values;
  return copy;
}

OptionSpec flag(const QStringList& names, const QString& help) {
  return OptionSpec{names, {}, help, {}, OptionKind::Flag, false, {}};
}

// The value options, one per kind.
OptionSpec text(const QStringList& n, const QString& v, const QString& h, const QString& f) {
  return valueOption(OptionKind::Text, n, v, h, f);
}
OptionSpec path(const QStringList& n, const QString& v, const QString& h, const QString& f) {
  return valueOption(OptionKind::Path, n, v, h, f);
}
OptionSpec number(const QStringList& n, const QString& v, const QString& h, const QString& f) {
  return valueOption(OptionKind::Number, n, v, h, f);
}
OptionSpec integer(const QStringList& n, const QString& v, const QString& h, const QString& f) {
  return valueOption(OptionKind::Integer, n, v, h, f);
}

std::vector<OptionSpec> operator+(std::vector<OptionSpec> options,
                                  const std::vector<OptionSpec>& more) {
  options.insert(options.end(), more.begin(), more.end());
  return options;
}

CommandSpec::CommandSpec(QString name, QString summary, std::vector<PositionalSpec> positionals,
                         std::vector<OptionSpec> options, std::vector<QStringList> alternatives)
    : name(std::move(name)),
      summary(std::move(summary)),
      positionals(std::move(positionals)),
      options(std::move(options)),
      alternatives(std::move(alternatives)) {}

const OptionSpec* CommandSpec::option(const QString& name) const {
  for (const OptionSpec& o : options)
    if (o.name() == name) return &o;
  return nullptr;
}

QString CommandSpec::alternativesText() const {
  QStringList sets;
  for (const QStringList& set : alternatives) {
    QStringList words;
    for (const QString& n : set) words << option(n)->usageText();
    sets << words.join(QLatin1Char(' '));
  }
  return QStringLiteral("(%1)").arg(sets.join(QStringLiteral(" | ")));
}

QString CommandSpec::usageLine() const {
  QStringList words{QStringLiteral("plumb"), name};
  for (const PositionalSpec& p : positionals) words << p.name;
  bool optional = false, alternativesShown = false;
  for (const OptionSpec& o : options) {
    if (inAlternative(*this, o.name())) {
      if (!alternativesShown) words << alternativesText();
      alternativesShown = true;
    } else if (o.required) {
      words << o.usageText();
    } else {
      optional = true;
    }
  }
  if (optional) words << QStringLiteral("[options]");
  return words.join(QLatin1Char(' '));
}

QString CommandSpec::helpText() const {
  QString out = QStringLiteral("Usage: %1\n%2\n").arg(usageLine(), summary);
  if (!positionals.empty()) out += QStringLiteral("\nArguments:\n");
  for (const PositionalSpec& p : positionals) out += helpRow(p.name, p.help);
  out += QStringLiteral("\nOptions:\n");
  for (const OptionSpec& o : options) {
    QString label = o.shownName().replace(QLatin1Char('/'), QStringLiteral(", "));
    if (!o.valueName.isEmpty()) label += QStringLiteral(" <%1>").arg(o.valueName);
    QString help = o.help;
    if (o.required) help += QStringLiteral(" Required.");
    if (!o.fallback.isEmpty()) help += QStringLiteral(" [default: %1]").arg(o.fallback);
    out += helpRow(label, help);
  }
  return out + helpRow(QStringLiteral("-h, --help"), QStringLiteral("Show this help."));
}

}  // namespace plumb::cli
