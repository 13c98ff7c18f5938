#!/usr/bin/env bash
# board.joint_link_over_uart: the host tool writes the joint controller's
# byte stream; the joint-link image runs under QEMU with it on UART0
# (-serial stdio: the stream in, the image's requests and commands out; the
# image's own report comes through semihosting on stderr). Passes if QEMU
# exits 0 (link counts and command hash match, joint_link_image.cpp) and the
# tool, reading the board's output as the joint controller would, finds the
# requests and commands in order with the commands hashing to the same value.
#   run_joint_link_image.sh STREAM_TOOL IMAGE WORKDIR
set -euo pipefail
tool=$1 image=$2 dir=$3
mkdir -p "$dir"
[ -x "$tool" ] || { echo "needs the host-release build: $tool not found"; exit 1; }
"$tool" "$dir/stream.bin"
rc=0
timeout 120 qemu-system-arm -M mps2-an500 -display none -monitor none -serial stdio \
  -semihosting-config enable=on,target=native -icount shift=0,align=off,sleep=off \
  -kernel "$image" <"$dir/stream.bin" >"$dir/board_output.bin" || rc=$?
echo "image exit status $rc"
check=$("$tool" --check "$dir/board_output.bin") || { echo "$check"; exit 1; }
echo "$check"
# The tool's own verdict, so that a stale tool without --check cannot pass.
grep -q "hash from the line=.* MATCH$" <<<"$check" || exit 1
[ "$rc" -eq 0 ] || exit 1
echo "BOARD_OUTPUT_OK"
