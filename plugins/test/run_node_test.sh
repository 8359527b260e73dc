#!/usr/bin/env bash
# Runs the node test against a live ROS master on the loopback:
#   run_node_test.sh PREFIX CLIENT SCENE
# starts `rosmaster --core` on a free port and waits for it (`roslaunch --wait` hangs on
# Debian 12), launches ompl_deform_planner.launch (the package found in the build tree's
# PREFIX) on SCENE and runs the GoogleTest CLIENT; then starts the node with bad parameters,
# each of which must end it with status 1 and a message naming the problem. Stops everything
# it started, also on failure or timeout. Debian's ROS tools need /usr/bin/python3 first.
set -u
prefix=$1 client=$2 scene=$3
export PATH=/usr/bin:/bin:$PATH
port=$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
ROS_HOME=$(mktemp -d)
export ROS_HOME ROS_MASTER_URI=http://127.0.0.1:$port ROS_IP=127.0.0.1
export ROS_PACKAGE_PATH=$prefix/share${ROS_PACKAGE_PATH:+:$ROS_PACKAGE_PATH}
export CMAKE_PREFIX_PATH=$prefix:/usr AMENT_PREFIX_PATH=$prefix:/usr
groups=()
cleanup() {
  for g in "${groups[@]}"; do kill -INT -- "-$g" 2>/dev/null; done
  sleep 1
  for g in "${groups[@]}"; do kill -KILL -- "-$g" 2>/dev/null; done
  rm -rf "$ROS_HOME"
}
trap cleanup EXIT
trap 'exit 124' INT TERM
setsid rosmaster --core -p "$port" >"$ROS_HOME/master.log" 2>&1 &
groups+=($!)
for _ in $(seq 100); do
  /usr/bin/python3 -c 'import rosgraph, sys; sys.exit(0 if rosgraph.is_master_online() else 1)' \
    2>/dev/null && break
  sleep 0.2
done
setsid roslaunch ompl_deform_plugins ompl_deform_planner.launch scene:="$scene" \
  milestones:=3000 seed:=1 &
groups+=($!)
"$client"
rc=$?
# Bad start-up parameters: the node exits with status 1 and a ROS_FATAL naming the problem.
node=$prefix/lib/ompl_deform_plugins/ompl_deform_planner
start_error() {  # start_error NAME EXPECTED-TEXT ARGS...
  local name=$1 expect=$2 out code
  shift 2
  out=$(timeout 30 "$node" __name:="$name" "$@" 2>&1)
  code=$?
  if [ "$code" -eq 1 ] && grep -qF -- "$expect" <<<"$out"; then
    echo "ok: $name exits naming '$expect'"
  else
    echo "FAILED: $name exited with $code, expected 1 and '$expect' in: $out"
    rc=1
  fi
}
start_error no_scene "missing parameter ~scene"
start_error missing_scene_file "/nonexistent/scene.yaml" _scene:=/nonexistent/scene.yaml
start_error zero_milestones "~milestones must be in [1, 1e7]" _scene:="$scene" _milestones:=0
start_error text_alpha "~alpha is not a number" _scene:="$scene" _alpha:=high
start_error negative_seed "~seed must be an integer >= 0" _scene:="$scene" _seed:=-3
exit $rc
