#!/usr/bin/env bash
# The board in the loop (mppi_vs_sim --board, docs/targets.md), as tests:
#   run_board_in_the_loop.sh identical SIM IMAGE POSES_FILE ID...
#     each pose (poses.csv ids; 113 is the paper's task #113) for 6 s (300
#     periods; task #113 12 s, 600, through its convergence at 9.9 s, and
#     it must succeed) on the board image under QEMU and on the host: every
#     period's command bits and status and the summary must be identical
#     (--compare-host prints IDENTICAL, else the first differing period).
#   run_board_in_the_loop.sh camerafaults SIM IMAGE POSES_FILE ID
#     12 s under a real camera's faults (frames 60 ms late, 10 % lost, point
#     1 hidden 1 s, a 5 px burst): identical to the host as above, every path
#     of the frame predictor taken, no zero command inside a bridge.
#   run_board_in_the_loop.sh deadline SIM TIGHT_IMAGE POSES_FILE ID
#     the image built with a budget below its step's time, for 2 s: every
#     step overruns, the loop serves the fallback (the plan of the last
#     finished step: none has finished, so zero) for five periods, then
#     commands zero; every period's kDeadlineOverrun reaches the host in the
#     reports, the episode completes, and no command moves the robot.
#   run_board_in_the_loop.sh linkfaults SIM IMAGE POSES_FILE ID
#     10 s (500 periods) with the simulated line losing 1 % of the frames in
#     each direction (--link-faults 0.01, seeded): the episode completes,
#     frames were lost both ways, every period's status on the board is what
#     the losses imply (status_mismatches 0: every bad frame rejected, no
#     good one lost) and every command is finite.
# Prints BOARD_IN_THE_LOOP_OK when every check holds.
set -euo pipefail
mode=$1 sim=$2 image=$3 poses=$4
shift 4
[ -x "$sim" ] || { echo "needs the host-release build: $sim not found"; exit 1; }
task=(--scheme mppi-ibvs --case 0 --samples 64 --horizon 56)
pose_of() {
  local p
  p=$(awk -F, -v id="$1" '$1 == id { print $2, $3, $4, $5, $6, $7 }' "$poses")
  [ -n "$p" ] || { echo "pose $1 not in $poses" >&2; exit 1; }
  echo "$p"
}
field() { grep -o "\"$1\":[^,}]*" <<<"$2" | head -1 | cut -d: -f2; }
tmp=$(mktemp)
trap 'rm -f "$tmp" "$tmp.summary"' EXIT
case $mode in
  identical)
    for id in "$@"; do
      duration=6 periods=300
      [ "$id" = 113 ] && duration=12 periods=600
      # shellcheck disable=SC2046  # the six numbers of the pose
      "$sim" "${task[@]}" --init $(pose_of "$id") --duration $duration --board "$image" --compare-host \
        2>"$tmp" >"$tmp.summary" || { echo "pose $id: $(cat "$tmp")"; exit 1; }
      echo "pose $id: $(cat "$tmp")"
      grep -q "^IDENTICAL: $periods periods" "$tmp" || exit 1
      if [ "$id" = 113 ]; then
        [ "$(field success "$(cat "$tmp.summary")")" = true ] || { echo "task #113 did not succeed on the board"; exit 1; }
        echo "task #113 on the board: success, convergence $(field convergence_time_s "$(cat "$tmp.summary")") s"
      fi
    done ;;
  camerafaults)
    # A real camera's faults: frames 60 ms late, 10 % lost, point 1 hidden for
    # 1 s, a 5 px burst. The board predicts as the host does, bit for bit.
    id=$1
    # shellcheck disable=SC2046
    "$sim" "${task[@]}" --init $(pose_of "$id") --duration 12 --latency 3 --drop-rate 0.1 --occlude 1 2 1 \
      --noise-burst 4 1 5 --board "$image" --compare-host 2>"$tmp" >"$tmp.summary" || { cat "$tmp"; exit 1; }
    echo "pose $id under camera faults: $(cat "$tmp")"
    grep -q "^IDENTICAL: 600 periods" "$tmp" || exit 1
    s=$(cat "$tmp.summary")
    for f in late_frames bridged_periods predicted_points gated_points; do
      [ "$(field $f "$s")" -gt 0 ] || { echo "no period took the prediction's path $f"; exit 1; }
    done
    [ "$(field zero_commands_bridged "$s")" -eq 0 ] || { echo "a bridged period commanded zero"; exit 1; }
    echo "late $(field late_frames "$s"), bridged $(field bridged_periods "$s"), hidden-point $(field predicted_points "$s") periods" ;;
  deadline)
    id=$1
    # shellcheck disable=SC2046
    board=$("$sim" "${task[@]}" --init $(pose_of "$id") --duration 2 --board "$image")
    echo "board: $board"
    overruns=$(field overruns "$board") faulted=$(field faulted_steps "$board") steps=$(field steps "$board")
    [ "$steps" -eq 100 ] || { echo "the episode did not complete"; exit 1; }
    [ "$overruns" -eq 100 ] || { echo "$overruns of 100 overruns reached the host"; exit 1; }
    [ "$faulted" -eq 100 ] || { echo "the overruns' statuses are not in the summary"; exit 1; }
    [ "$(field commands_finite "$board")" = true ] || { echo "a command was not finite"; exit 1; }
    [ "$(field max_abs_v "$board")" = 0.0 ] && [ "$(field max_abs_w "$board")" = 0.0 ] ||
      { echo "a command moved the robot"; exit 1; }
    echo "overruns=$overruns faulted_steps=$faulted of $steps periods, every command zero" ;;
  linkfaults)
    id=$1
    # shellcheck disable=SC2046
    board=$("$sim" "${task[@]}" --init $(pose_of "$id") --duration 10 --board "$image" --link-faults 0.01)
    echo "board: $board"
    [ "$(field steps "$board")" -eq 500 ] || { echo "the episode did not complete"; exit 1; }
    to=$(( $(field features_lost "$board") + $(field answers_lost "$board") ))
    from=$(( $(field requests_lost "$board") + $(field commands_lost "$board") + $(field reports_lost "$board") ))
    [ "$to" -gt 0 ] && [ "$from" -gt 0 ] || { echo "the line lost no frame in one direction"; exit 1; }
    [ "$(field status_mismatches "$board")" -eq 0 ] || { echo "a period's status is not what the losses imply"; exit 1; }
    [ "$(field commands_finite "$board")" = true ] || { echo "a command was not finite"; exit 1; }
    echo "frames lost: $to to the board, $from from it; every status as the losses imply" ;;
  *) echo "usage: $0 identical|camerafaults|deadline|linkfaults SIM IMAGE POSES_FILE ID..."; exit 2 ;;
esac
echo BOARD_IN_THE_LOOP_OK
