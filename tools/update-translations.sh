#!/usr/bin/env bash
# Refreshes translations/*.ts from the sources (the one command for translators): new strings
# appear unfinished, removed ones go. tools/check-translations.sh fails until every entry is
# translated.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
lupdate -silent -I app -I engine -no-obsolete -locations none app/studio app/core/ParameterCatalog.cpp app/core/ErrorText.cpp \
  -ts translations/plumb_es.ts translations/plumb_de.ts
