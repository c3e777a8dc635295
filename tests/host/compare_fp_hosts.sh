#!/usr/bin/env bash
# The -ffast-math host and the plain host must print the same hash; the fast-math one must run
# with FTZ/DAZ on (else the test proves nothing) and find its mode restored.
set -euo pipefail
fast=$("$1"); plain=$("$2")
echo "fast-math host: $fast"; echo "plain host:     $plain"
grep -q "FTZ/DAZ on" <<<"$fast"
grep -q "FTZ/DAZ off" <<<"$plain"
[ "$(head -1 <<<"$fast")" = "$(head -1 <<<"$plain")" ]
