#!/usr/bin/env bash
# The core's folders depend one way: each may include only the folders
# below it (and itself). Prints every include that breaks the order.
#   common <- scene <- physics <- planning <- study;  common <- base <- physics
# (base, the robot's base kinematics and limits, uses only common; the
# execution world runs the base's limiter, so physics and above may use base).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
declare -A allowed=(
  [common]="common"
  [scene]="common scene"
  [physics]="common scene base physics"
  [planning]="common scene base physics planning"
  [study]="common scene base physics planning study"
  [base]="common base"
)
bad=0
for folder in "${!allowed[@]}"; do
  for file in "$root/include/grasp_in_clutter/core/$folder"/*.h "$root/src/core/$folder"/*.cpp; do
    [ -e "$file" ] || continue
    while read -r used; do
      case " ${allowed[$folder]} " in
        *" $used "*) ;;
        *) echo "${file#$root/}: includes core/$used/ (a $folder file may use: ${allowed[$folder]})"; bad=1 ;;
      esac
    done < <(grep -oE '#include "grasp_in_clutter/core/[a-z_]+/' "$file" | sed -E 's|.*core/([a-z_]+)/|\1|' | sort -u)
  done
done
# Nothing may sit in the core outside a folder.
for stray in "$root"/include/grasp_in_clutter/core/*.h "$root"/src/core/*.cpp; do
  [ -e "$stray" ] && { echo "${stray#$root/}: not in a concept folder"; bad=1; }
done
exit $bad
