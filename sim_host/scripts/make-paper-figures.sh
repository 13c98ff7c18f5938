#!/usr/bin/env bash
# The paper's figures and Table III, made by the simulator (results/figures/,
# results/table-iii.md). Each MPPI figure is made with both profiles.
#   bash sim_host/scripts/make-paper-figures.sh [PART...]
# PART: task113 table3 table3poses trials depth task45 retreat pc2 faults schemes histograms
# (default: all but the two long campaign runs, table3poses and trials).
# Run from the repository root after the host-release build; about 30 min on
# two cores. Trajectories (CSV) go to $WORK (default /tmp/mppi_vs_figures);
# with REUSE=1 a run whose trajectory and summary are there is not run again
# (to redraw the figures only).
set -euo pipefail
bin=${MPPI_VS_BIN:-build/host-release/sim_host}
sim="$bin/mppi_vs_sim --threads 2"
plot=$bin/mppi_vs_plot
out=results/figures
work=${WORK:-/tmp/mppi_vs_figures}
mkdir -p "$out" "$work"
t113="--init 0.44 -0.23 -1.35 10.95 -20.48 -50.15"
t45="--init 0.115 -0.197 -1.311 1.67 -19.58 -109.34"
t15="--init 0.74 0.29 -1.13 38.69 -11.09 -95.65"
t12="--init -0.397 0.001 -0.811 2.59 26.59 60.83"
t100="--init 0.024 0.038 -0.696 2.95 7.45 -133.56"
campaign=${MPPI_VS_CAMPAIGN:-$bin/mppi_vs_campaign}
parts=${*:-task113 table3 depth task45 retreat pc2 faults schemes histograms}

# run NAME FLAGS...: one task, its trajectory and summary under $work.
run() {
  local name=$1
  shift
  if [ -n "${REUSE:-}" ] && [ -f "$work/$name.csv" ] && [ -f "$work/$name.json" ]; then
    cat "$work/$name.json"
    return
  fi
  $sim "$@" --trajectory "$work/$name.csv" --summary-json "$work/$name.json"
}
field() { grep -o "\"$2\":[^,}]*" "$work/$1.json" | cut -d: -f2; }

table3() {  # Table III: MPPI-PBVS eq. 18 on task #15, points that leave the image per w2
  local f=results/table-iii.md
  {
    echo "# Table III: MPPI-PBVS (eq. 18) on task #15, the points that leave the image per w2"
    echo
    echo "Made by \`bash sim_host/scripts/make-paper-figures.sh table3\`: \`mppi_vs_sim --scheme mppi-pbvs"
    echo "--visibility eq18 --w2 W $t15 --duration 30 --out-of-image continue\`, w1 = 35 (Table I)."
    echo "With \`--out-of-image continue\` the features are tracked beyond the image border, as in the"
    echo "paper's ViSP simulation, and p_out counts the points that left the image at some time (the"
    echo "campaign's rule, \`stop\`, ends the episode at the first). Outcome: whether the pose error fell"
    echo "below 3 mm (converged) within the 30 s. The paper does not name the task; its text discusses"
    echo "task #15 around the table. Reading: results/figures/README.md."
    echo
    echo "| w2 | paper p_out | ours, paper profile | outcome | ours, default profile | outcome |"
    echo "|---|---|---|---|---|---|"
  } > "$f"
  local paper=([1]=3 [2]=2 [5]=1 [10]=1 [20]=None [50]=None [150]=-)
  for w2 in 1 2 5 10 20 50 150; do
    local row="| $w2 | ${paper[$w2]} |"
    for profile in paper default; do
      run "t15-pbvs-w2-$w2-$profile" --scheme mppi-pbvs --visibility eq18 --w2 "$w2" $t15 --duration 30 \
        --out-of-image continue --profile "$profile" > /dev/null
      local n s
      n=$(field "t15-pbvs-w2-$w2-$profile" points_out)
      s=$(field "t15-pbvs-w2-$w2-$profile" converged)
      row+=" $n | $([ "$s" = true ] && echo converged || echo "did not converge") |"
    done
    echo "$row" >> "$f"
  done
  table3_poses_section >> "$f"
}

task113() {  # Fig. "MPPI-IBVS and C-IBVS for task #113": Test 1's conditions, both profiles, 90 s
  run t113-mppi-ibvs-paper --scheme mppi-ibvs --profile paper $t113 --duration 90 > /dev/null
  cp "$work/t113-mppi-ibvs-paper.json" "$out/task113-mppi-ibvs.json"
  $plot task "$work/t113-mppi-ibvs-paper.csv" "$out/task113-mppi-ibvs"
  run t113-mppi-ibvs-default --scheme mppi-ibvs $t113 --duration 90 > /dev/null
  $plot task "$work/t113-mppi-ibvs-default.csv" "$out/task113-mppi-ibvs-default"
  run t113-c-ibvs --scheme c-ibvs $t113 --duration 60 > /dev/null
  cp "$work/t113-c-ibvs.json" "$out/task113-c-ibvs.json"
  $plot task "$work/t113-c-ibvs.csv" "$out/task113-c-ibvs"
}

table3poses() {  # Table III over the 120 poses: eq. 18 at w2 = 1 and 10 (about 1 h on two cores, resumable)
  local dir=results/table-iii
  mkdir -p "$dir"
  "$campaign" --tests-file sim_host/data/campaign/tests-table-iii.csv --jobs 2 --quiet --out "$dir/paper.jsonl"
  "$campaign" --tests-file sim_host/data/campaign/tests-table-iii.csv --jobs 2 --quiet --out "$dir/default.jsonl" \
    --extra "--profile default"
  table3  # rewrites results/table-iii.md with these rows
}

# poses_row FILE TEST LABEL: one Markdown row of P_out and N_success over a run's 120 poses.
poses_row() {
  local n p s
  n=$(grep -c "\"test\":$2," "$1")
  p=$(grep "\"test\":$2," "$1" | grep -c '"p_out":true' || true)
  s=$(grep "\"test\":$2," "$1" | grep -c '"success":true' || true)
  echo "| $3 | $p of $n | $s of $n |"
}

# The over-the-poses section of results/table-iii.md, from table3poses' files (when present).
table3_poses_section() {
  local dir=results/table-iii
  [ -f "$dir/paper.jsonl" ] || return 0
  echo
  echo "## Over the campaign's 120 poses (an extension)"
  echo
  echo "Made by \`bash sim_host/scripts/make-paper-figures.sh table3poses\`: the rows of"
  echo "\`sim_host/data/campaign/tests-table-iii.csv\` (30 s episodes, the campaign's rule: an episode"
  echo "that loses a point ends and counts in P_out), JSON lines in \`results/table-iii/\`. w2 = 150 is"
  echo "Table I's value: the campaign's Test 28 (90 s episodes; P_out within 90 s bounds P_out within 30 s)."
  echo
  echo "| run | P_out (poses where a point left the image) | N_success (converged and met R_LM within the episode) |"
  echo "|---|---|---|"
  poses_row "$dir/paper.jsonl" 31 "w2 = 1, paper profile, 30 s"
  poses_row "$dir/paper.jsonl" 32 "w2 = 10, paper profile, 30 s"
  poses_row results/campaign/test28.jsonl 28 "w2 = 150, paper profile, 90 s (Test 28)"
  [ -f "$dir/default.jsonl" ] || return 0
  poses_row "$dir/default.jsonl" 31 "w2 = 1, default profile, 30 s"
  poses_row "$dir/default.jsonl" 32 "w2 = 10, default profile, 30 s"
}

trials() {  # histogram (a): Test 1 with two more seeds over the 120 poses, both profiles (about 3 h on two cores, resumable)
  mkdir -p results/campaign-trials
  for seed in 2 3; do
    "$campaign" --tests 1 --jobs 2 --quiet --extra "--seed $seed" --out "results/campaign-trials/test01-seed$seed.jsonl"
  done
  for seed in 2 3; do  # the default profile's trial 1 is results/campaign-default/test01.jsonl
    "$campaign" --tests 1 --jobs 2 --quiet --extra "--profile default --seed $seed" \
      --out "results/campaign-trials/test01-default-seed$seed.jsonl"
  done
}

depth() {  # the depth-estimate offsets on task #113: Z_i(0) x 0.5 ... x 3
  local law label runs
  for law in c-ibvs mppi-ibvs-paper mppi-ibvs-default; do
    runs=()
    for off in -0.5 0 0.5 1 2; do
      case $law in
        c-ibvs) run "t113-depth-$off-$law" --scheme c-ibvs $t113 --duration 60 --depth-offset "$off" > /dev/null ;;
        *) run "t113-depth-$off-$law" --scheme mppi-ibvs $t113 --duration 60 --depth-offset "$off" \
             --profile "${law#mppi-ibvs-}" > /dev/null ;;
      esac
      label="offset $(awk -v o="$off" 'BEGIN { printf "%+d %%", 100 * o }')"
      runs+=("$label=$work/t113-depth-$off-$law.csv")
    done
    $plot overlay "$out/task113-depth-offset-$law" "${runs[@]}"
  done
}

task45() {  # task #45: constrained (w_max = 0.3 rad/s, v_max = 0.5 m/s) and unconstrained velocity
  for profile in paper default; do
    run "t45-mppi-ibvs-$profile" --scheme mppi-ibvs $t45 --duration 60 --profile "$profile" > /dev/null
    run "t45-mppi-ibvs-$profile-constrained" --scheme mppi-ibvs $t45 --duration 60 --profile "$profile" \
      --vmax 0.5 --wmax 0.3 > /dev/null
    $plot task "$work/t45-mppi-ibvs-$profile.csv" "$out/task45-mppi-ibvs-$profile-unconstrained"
    $plot task "$work/t45-mppi-ibvs-$profile-constrained.csv" "$out/task45-mppi-ibvs-$profile-constrained"
  done
  run t45-c-ibvs --scheme c-ibvs $t45 --duration 30 > /dev/null
  $plot task "$work/t45-c-ibvs.csv" "$out/task45-c-ibvs"
}

retreat() {  # the 155 deg rotation about the optical axis, with Z_max = 1.1 m and Test 11's twist bounds
  local rot="--init 0 0 -0.75 0 0 155"
  for profile in paper default; do
    run "retreat-mppi-ibvs-$profile-bounded" --scheme mppi-ibvs $rot --zmax 1.1 --vmax 0.5 --wmax 0.3 --duration 60 \
      --profile "$profile" > /dev/null
    $plot task "$work/retreat-mppi-ibvs-$profile-bounded.csv" "$out/retreat155-mppi-ibvs-$profile-zmax"
  done
  run retreat-c-ibvs --scheme c-ibvs $rot --duration 20 > /dev/null
  $plot task "$work/retreat-c-ibvs.csv" "$out/retreat155-c-ibvs"
}

pc2() {  # tasks #12 and #100 towards Pc2*
  local task init profile
  for task in 12 100; do
    init=$([ $task = 12 ] && echo "$t12" || echo "$t100")
    for profile in paper default; do
      run "t$task-pc2-$profile" --scheme mppi-ibvs $init --desired pc2 --duration 60 --profile "$profile" > /dev/null
      $plot task "$work/t$task-pc2-$profile.csv" "$out/task$task-pc2-mppi-ibvs-$profile" pc2
    done
    run "t$task-pc2-c-ibvs" --scheme c-ibvs $init --desired pc2 --duration 60 > /dev/null
    $plot task "$work/t$task-pc2-c-ibvs.csv" "$out/task$task-pc2-c-ibvs" pc2
  done
}

faults() {  # task #113 under Test 14's noise and Tests 15-17's camera errors
  local name flags law profile
  for name in noise calib15 calib16 calib17; do
    case $name in
      noise) flags="--noise" ;;
      calib15) flags="--calib 0.3 0 0 0 0" ;;
      calib16) flags="--calib -0.6 0 0 0 0" ;;
      calib17) flags="--calib 0.3 -0.2 0.2 -0.15 0.15" ;;
    esac
    for profile in paper default; do
      run "t113-$name-mppi-ibvs-$profile" --scheme mppi-ibvs $t113 $flags --duration 60 --profile "$profile" > /dev/null
      $plot task "$work/t113-$name-mppi-ibvs-$profile.csv" "$out/task113-$name-mppi-ibvs-$profile"
    done
    run "t113-$name-c-ibvs" --scheme c-ibvs $t113 $flags --duration 60 > /dev/null
    $plot task "$work/t113-$name-c-ibvs.csv" "$out/task113-$name-c-ibvs"
  done
}

schemes() {  # task #113 with MPPI-3DVS and C-3DVS; task #15 with MPPI-PBVS (eq. 17) and C-PBVS
  for profile in paper default; do
    run "t113-mppi-3dvs-$profile" --scheme mppi-3dvs $t113 --duration 60 --profile "$profile" > /dev/null
    $plot task "$work/t113-mppi-3dvs-$profile.csv" "$out/task113-mppi-3dvs-$profile"
    run "t15-mppi-pbvs-eq17-$profile" --scheme mppi-pbvs --visibility eq17 $t15 --duration 60 \
      --profile "$profile" > /dev/null
    $plot task "$work/t15-mppi-pbvs-eq17-$profile.csv" "$out/task15-mppi-pbvs-eq17-$profile"
  done
  run t113-c-3dvs --scheme c-3dvs $t113 --duration 60 > /dev/null
  $plot task "$work/t113-c-3dvs.csv" "$out/task113-c-3dvs"
  run t15-c-pbvs --scheme c-pbvs $t15 --duration 60 > /dev/null
  $plot task "$work/t15-c-pbvs.csv" "$out/task15-c-pbvs"
}

histograms() {  # convergence times from the committed campaign files
  $plot histogram "$out/convergence" results/campaign/test*.jsonl
  $plot histogram --by-test "$out/convergence-case" results/campaign/test0[1-4].jsonl
  $plot histogram "$out/convergence-default" results/campaign-default/test*.jsonl
  # (a) three trials of Test 1: the campaign's seed and the two of the trials part, per profile.
  if [ -f results/campaign-trials/test01-seed3.jsonl ]; then
    cp results/campaign/test01.jsonl "$work/test01-seed1.jsonl"
    $plot histogram --by-file "$out/convergence-trial" "$work/test01-seed1.jsonl" \
      results/campaign-trials/test01-seed2.jsonl results/campaign-trials/test01-seed3.jsonl
  fi
  if [ -f results/campaign-trials/test01-default-seed3.jsonl ]; then
    cp results/campaign-default/test01.jsonl "$work/test01-default-seed1.jsonl"
    $plot histogram --by-file "$out/convergence-trial" "$work/test01-default-seed1.jsonl" \
      results/campaign-trials/test01-default-seed2.jsonl results/campaign-trials/test01-default-seed3.jsonl
  fi
}

for part in $parts; do
  echo "== $part" >&2
  "$part"
done
