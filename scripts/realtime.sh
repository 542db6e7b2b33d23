#!/bin/bash
# A launch-prefix: runs the rest of the line under the real-time FIFO
# scheduler at priority $1 (1-99; 0: as it is), so that the nodelet manager's
# threads (command stream, estimator, base controller, simulator, ROS I/O)
# preempt any other load on the machine. The planner's own threads drop back
# to the normal scheduler (core/common/thread_priority.h). Without the
# privilege (root, or an rtprio limit: `ulimit -r`, /etc/security/limits.conf)
# it warns and runs the command at normal priority.
#   launch-prefix="$(find grasp_in_clutter)/scripts/realtime.sh 10"
priority=$1
shift
if [ "$priority" -gt 0 ]; then
  if chrt -f "$priority" true 2> /dev/null; then exec chrt -f "$priority" "$@"; fi
  echo "[WARN] realtime.sh: no permission for real-time priority $priority (needs root or ulimit -r >= $priority):" \
    "$(basename "$1") runs at normal priority, and its command stream may pause on a busy machine" >&2
fi
exec "$@"
