#!/usr/bin/env bash
# Every lesson validates against docs/lessons.schema.json (python3-jsonschema, as
# core.trace_schema), and the viewer lists them all (--list-lessons: exit 0, a line each).
set -euo pipefail
viewer="$1"; schema="$2"; dir="$3"
/usr/bin/python3 - "$schema" "$dir"/*.json <<'PY'
import json, sys
import jsonschema
schema = json.load(open(sys.argv[1]))
jsonschema.Draft7Validator.check_schema(schema)
for path in sys.argv[2:]:
    jsonschema.validate(json.load(open(path)), schema, cls=jsonschema.Draft7Validator)
    print(f"{path}: valid")
PY
n=$(ls "$dir"/*.json | wc -l)
lines=$(WEECBS_LESSONS_DIR="$dir" "$viewer" --list-lessons | wc -l)
test "$lines" -eq "$n" || { echo "--list-lessons printed $lines lines for $n lessons"; exit 1; }
# a broken lesson: exit 2, the file and the field named
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
s='{"title":"a","text":"b"}'
printf '{"id":"x","title":"X","steps":[{"title":"a","text":"b","instance":"r-loop","nodee":1},%s,%s,%s,%s]}' "$s" "$s" "$s" "$s" > "$tmp/bad.json"
set +e
err=$(WEECBS_LESSONS_DIR="$tmp" "$viewer" --list-lessons 2>&1 >/dev/null); code=$?
set -e
test $code -eq 2 || { echo "exit $code, not 2"; exit 1; }
case "$err" in *"bad.json: steps[0].nodee: unknown field"*) ;; *) echo "message: $err"; exit 1;; esac
echo ok
