#!/usr/bin/env bash
# Starts and stops a private rcssserver3d for keepaway3d's live commands and tests.
#
#   scripts/rcssserver3d.sh start [--sync] [--agent-port N] [--monitor-port N] [--home DIR]
#       prints "PID AGENT_PORT MONITOR_PORT" once the server listens (port 0, the default here,
#       picks a free one). --sync: agent sync mode with the real-time timer off, the server
#       stepping as fast as the agents answer; without it real time, no sync.
#   scripts/rcssserver3d.sh stop PID
#       SIGKILL (the server ignores SIGTERM) and waits until the process is gone.
#
# The server is the rcssserver3d on PATH, else /opt/rcssserver3d/bin/rcssserver3d. It gets a
# private HOME whose .simspark/ holds edited copies of its spark.rb and rcssserver3d.rb (it reads
# ~/.simspark first); the installed files are never changed. The copies always run the server
# single-threaded ($serverMultiThreadedMode and $threadedAgentControl false): under Ruby 3.1 its
# multi-threaded mode crashes when a monitor connects.
# Exit status 2 on bad use or no server installed, 1 when it does not come up.
set -u
die() { echo "rcssserver3d.sh: $2" >&2; exit "$1"; }

cmd=${1:-}; shift || true
case "$cmd" in
  stop)
    pid=${1:-}
    case "$pid" in ''|*[!0-9]*) die 2 "stop needs a process id" ;; esac
    [ "$(cat /proc/"$pid"/comm 2>/dev/null)" = rcssserver3d ] || die 2 "process $pid is not an rcssserver3d"
    kill -KILL "$pid"
    for _ in $(seq 1 100); do kill -0 "$pid" 2>/dev/null || exit 0; sleep 0.05; done
    die 1 "process $pid still running after SIGKILL" ;;
  start) ;;
  *) die 2 "usage: rcssserver3d.sh start [--sync] [--agent-port N] [--monitor-port N] [--home DIR] | stop PID" ;;
esac

sync=0 agent_port=0 monitor_port=0 home=""
while [ $# -gt 0 ]; do
  case "$1" in
    --sync) sync=1 ;;
    --agent-port) agent_port=${2:?}; shift ;;
    --monitor-port) monitor_port=${2:?}; shift ;;
    --home) home=${2:?}; shift ;;
    *) die 2 "unknown option $1" ;;
  esac
  shift
done

bin=$(command -v rcssserver3d 2>/dev/null || true)
[ -n "$bin" ] || { [ -x /opt/rcssserver3d/bin/rcssserver3d ] && bin=/opt/rcssserver3d/bin/rcssserver3d; }
[ -n "$bin" ] || die 2 "no rcssserver3d on PATH or in /opt/rcssserver3d"
prefix=$(cd "$(dirname "$(readlink -f "$bin")")/.." && pwd)
spark=$(find "$prefix/share" -name spark.rb -path '*simspark*' 2>/dev/null | head -1)
server=$(find "$prefix/share" -name rcssserver3d.rb 2>/dev/null | head -1)
[ -n "$spark" ] && [ -n "$server" ] || die 2 "no spark.rb or rcssserver3d.rb under $prefix/share"

pick_port() { python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }
in_use() { ss -ltnH 2>/dev/null | awk '{print $4}' | grep -Eq "[:.]$1\$"; }
[ "$agent_port" = 0 ] && agent_port=$(pick_port)
[ "$monitor_port" = 0 ] && monitor_port=$(pick_port)
for p in "$agent_port" "$monitor_port"; do in_use "$p" && die 1 "port $p is in use"; done

[ -n "$home" ] || home=$(mktemp -d "${TMPDIR:-/tmp}/ka-rcssserver3d.XXXXXX")
mkdir -p "$home/.simspark"
sed -e 's/^\$serverMultiThreadedMode *= *true/$serverMultiThreadedMode = false/' \
    -e 's/^\$threadedAgentControl *= *true/$threadedAgentControl = false/' "$spark" > "$home/.simspark/spark.rb"
cp "$server" "$home/.simspark/rcssserver3d.rb"
if [ "$sync" = 1 ]; then
  sed -i 's/^\$agentSyncMode *= *false/$agentSyncMode = true/' "$home/.simspark/spark.rb"
  sed -i 's/^\$enableRealTimeMode *= *true/$enableRealTimeMode = false/' "$home/.simspark/rcssserver3d.rb"
fi
for d in "$prefix/lib/simspark" "$prefix/lib/rcssserver3d"; do
  [ -d "$d" ] && LD_LIBRARY_PATH=$d${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}
done
export LD_LIBRARY_PATH
(cd "$home" && HOME=$home exec setsid "$bin" --agent-port "$agent_port" --server-port "$monitor_port" \
  > "$home/server.log" 2>&1 < /dev/null) &
pid=$!
for _ in $(seq 1 300); do
  if in_use "$agent_port" && in_use "$monitor_port"; then echo "$pid $agent_port $monitor_port"; exit 0; fi
  kill -0 "$pid" 2>/dev/null || die 1 "rcssserver3d exited; see $home/server.log"
  sleep 0.1
done
kill -KILL "$pid" 2>/dev/null
die 1 "rcssserver3d did not listen within 30 s; see $home/server.log"
