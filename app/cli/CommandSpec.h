#pragma once
// What a `plumb` command takes, declared once: its name, positional arguments and a table of
// options. The parser is built from it, required options and typed values are checked against
// it, and the usage line, the command's --help and `plumb --help` are written from it.

#include <QString>
#include <QStringList>
#include <vector>

namespace plumb::cli {

enum class OptionKind { Flag, Text, Path, Number, Integer };

struct OptionSpec {
  QStringList names;  ///< {"o", "output"}: a one-letter name first, the long name last.
  QString valueName;  ///< "DIR"; empty for a flag.
  QString help;       ///< One sentence.
  QString fallback;   ///< The default value; empty: none.
  OptionKind kind = OptionKind::Flag;
  bool required = false;
  QStringList choices;  ///< The values a Text option accepts; empty: any.

  /// The long name, by which commands read the option ("output").
  QString name() const { return names.last(); }
  /// "-o/--output" or "--pack": how messages and help name it.
  QString shownName() const;
  /// "-o PACK" or "--json": how a usage line shows it.
  QString usageText() const;

  OptionSpec require() const;
  OptionSpec oneOf(const QStringList& values) const;
};

OptionSpec flag(const QStringList& names, const QString& help);

/// Options that take a value of one kind: `integer({"rooms"}, "N", "Rooms.", "0")`.
OptionSpec text(const QStringList& names, const QString& valueName, const QString& help,
                const QString& fallback = {});
OptionSpec path(const QStringList& names, const QString& valueName, const QString& help,
                const QString& fallback = {});
OptionSpec number(const QStringList& names, const QString& valueName, const QString& help,
                  const QString& fallback = {});
OptionSpec integer(const QStringList& names, const QString& valueName, const QString& help,
                   const QString& fallback = {});

struct PositionalSpec {
  QString name;  ///< "MODEL", "apartment|lab".
  QString help;
};

/// Appends `more` to `options` (a shared group to a command's own table).
std::vector<OptionSpec> operator+(std::vector<OptionSpec> options,
                                  const std::vector<OptionSpec>& more);

struct CommandSpec {
  CommandSpec(QString name, QString summary, std::vector<PositionalSpec> positionals,
              std::vector<OptionSpec> options, std::vector<QStringList> alternatives = {});

  QString name;     ///< "prepare", or "session replay" for an action of `session`.
  QString summary;  ///< One line, for `plumb --help` and the top of the command's help.
  std::vector<PositionalSpec> positionals;  ///< All required, in order.
  std::vector<OptionSpec> options;
  /// Exactly one of these sets of options is given (`--room` or `--pose`); empty: no such rule.
  std::vector<QStringList> alternatives;

  const OptionSpec* option(const QString& name) const;
  /// "(--room ID | --pose X,Y,Z,H)".
  QString alternativesText() const;
  /// "plumb prepare MODEL -o PACK [options]".
  QString usageLine() const;
  /// The whole --help text.
  QString helpText() const;
};

/// A row of a help list: `label`, then `description` from a fixed column on, wrapped.
QString helpRow(const QString& label, const QString& description);

}  // namespace plumb::cli
