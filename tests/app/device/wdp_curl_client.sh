#!/usr/bin/env bash
# A Windows Device Portal client written only from Microsoft's public documentation of the
# Device Portal core API ("App File Explorer", "App Manager") and its CSRF rule: plain curl,
# nothing from Plumb. It must work against plumb-headset unchanged, as against a HoloLens.
#   wdp_curl_client.sh URL USER PASSWORD WORKDIR
set -euo pipefail
url=$1 user=$2 password=$3 work=$4
mkdir -p "$work"
jar="$work/cookies"
rm -f "$jar"
fail() { echo "FAILED: $*" >&2; exit 1; }
# Every call authenticates; the cookie jar keeps the CSRF-Token cookie a GET sets.
get() { curl -fsS -k -u "$user:$password" -c "$jar" -b "$jar" "$@"; }
token() { awk '$6 == "CSRF-Token" { t = $7 } END { print t }' "$jar" 2>/dev/null; }
change() {  # non-GET requests carry X-CSRF-Token equal to the cookie (HTTPS)
  local t; t=$(token)
  curl -fsS -k -u "$user:$password" -c "$jar" -b "$jar" ${t:+-H "X-CSRF-Token: $t"} "$@"
}
json() { /usr/bin/python3 -c "import json,sys; d=json.load(sys.stdin); print($1)"; }

# App Manager: the installed packages; the app's PackageFullName.
pfn=$(get "$url/api/app/packagemanager/packages" |
  json "[p['PackageFullName'] for p in d['InstalledPackages'] if p['Name'] == 'Plumb'][0]")
echo "package: $pfn"

# App File Explorer.
get "$url/api/filesystem/apps/knownfolders" | json "'LocalAppData' in d['KnownFolders']" | grep -qx True ||
  fail "LocalAppData is not a known folder"
q="knownfolderid=LocalAppData&packagefullname=$pfn"
folders=$(get "$url/api/filesystem/apps/files?$q&path=%5CLocalState" |
  json "' '.join(i['Name'] for i in d['Items'] if i['Type'] & 0x10)")
echo "LocalState folders: $folders"
[[ " $folders " == *" requests "* ]] || fail "no requests folder in LocalState"

echo "written by a plain client" > "$work/curl-test.txt"   # 26 bytes
change -F "file=@$work/curl-test.txt" "$url/api/filesystem/apps/file?$q&path=%5CLocalState%5Crequests&extract=false" >/dev/null
size=$(get "$url/api/filesystem/apps/files?$q&path=%5CLocalState%5Crequests" |
  json "[i['FileSize'] for i in d['Items'] if i['Name'] == 'curl-test.txt'][0]")
[ "$size" = 26 ] || fail "listed size $size, not 26"
get -o "$work/back.txt" "$url/api/filesystem/apps/file?$q&path=%5CLocalState%5Crequests&filename=curl-test.txt"
cmp -s "$work/curl-test.txt" "$work/back.txt" || fail "downloaded bytes differ"
change -X POST "$url/api/filesystem/apps/rename?$q&path=%5CLocalState%5Crequests&filename=curl-test.txt&newfilename=renamed.txt" >/dev/null
get -o "$work/renamed.txt" "$url/api/filesystem/apps/file?$q&path=%5CLocalState%5Crequests&filename=renamed.txt"
cmp -s "$work/curl-test.txt" "$work/renamed.txt" || fail "renamed file differs"
change -X DELETE "$url/api/filesystem/apps/file?$q&path=%5CLocalState%5Crequests&filename=renamed.txt" >/dev/null
code=$(curl -sk -o /dev/null -w '%{http_code}' -u "$user:$password" \
  "$url/api/filesystem/apps/file?$q&path=%5CLocalState%5Crequests&filename=renamed.txt")
[ "$code" = 404 ] || fail "a deleted file answers $code, not 404"
# The app's status, as any client reads it.
get "$url/api/filesystem/apps/file?$q&path=%5CLocalState&filename=status.json" | json "d['app']" | grep -qx Plumb ||
  fail "status.json is not the app's"
echo "all WDP calls behaved as documented"
