#!/bin/bash
# Fingerprints of the on-policy trainer's numbers, for refactors that must not change them: 13 short
# in-process sessions (hopper, seed 3, 6000 env steps) covering every algorithm and the options
# that take other code paths. Prints, per session, the md5 of progress.csv without its
# wall-clock column and of checkpoint.ck (without its budget record). Run it before and after a
# change and diff the two:
#   scripts/bitwise_check.sh /tmp/before > before.txt; ...; scripts/bitwise_check.sh /tmp/after > after.txt
#   diff before.txt after.txt
# Needs the build of scripts/setup.sh; takes about a minute and a half on 2 cores.
set -eo pipefail  # not -u: ROS's setup.bash reads unset variables
root="$(cd "$(dirname "$0")/.." && pwd)"
out=${1:?usage: bitwise_check.sh OUTPUT_DIR}
source "$root/build/.ws/devel/setup.bash"
source "$root/scripts/loopback.sh"
export PATH=/usr/bin:$PATH
rm -rf "$out"; mkdir -p "$out"
printf 'bc: {epochs: 3}\n' > "$out/warm_start.yaml"
printf 'reward_normalization: return_std\ndisc_obs_normalizer: expert\ndisc_epochs: 2\n' > "$out/scaled.yaml"
printf 'vr_center: true\nvr_scale: log\n' > "$out/centered_log.yaml"
port=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
# progress.csv without the wall clock and without the off-policy learners' columns (zero for these
# algorithms, and absent before them): the fingerprints stay comparable with older builds.
fingerprint_columns() {
  awk -F, -v skip="env_steps_per_sec updates update_to_data replay_size q1 q2 critic_loss actor_loss alpha sac_entropy" '
    NR == 1 { n = split(skip, s, " "); for (i = 1; i <= n; ++i) drop[s[i]] = 1
              for (i = 1; i <= NF; ++i) keep[i] = !($i in drop) }
    { line = ""; for (i = 1; i <= NF; ++i) if (keep[i]) line = line (line == "" ? "" : ",") $i; print line }'
}
# checkpoint.ck without the session's budget record (session.total_env_steps, absent before it),
# resealed as the writer seals a file: the fingerprints stay comparable with older builds.
checkpoint_fingerprint() {
  python3 - "$1" <<'PY'
import hashlib, struct, sys
data = open(sys.argv[1], "rb").read()
count, at, kept = struct.unpack_from("<I", data, 12)[0], 16, []
for _ in range(count):
    start, (n,) = at, struct.unpack_from("<I", data, at)
    name = data[at + 4:at + 4 + n]
    is_bytes, (length,) = data[at + 4 + n], struct.unpack_from("<Q", data, at + 5 + n)
    at += 13 + n + length * (1 if is_bytes else 8)  # bytes, or doubles
    if name != b"session.total_env_steps":
        kept.append(data[start:at])
out = data[:12] + struct.pack("<I", len(kept)) + b"".join(kept)
h = 14695981039346656037
for byte in out:
    h = ((h ^ byte) * 1099511628211) & (2**64 - 1)
print(hashlib.md5(out + struct.pack("<Q", h)).hexdigest()[:12])
PY
}
run() {
  local name=$1; shift
  roslaunch -p "$port" gail_vr train.launch task:=hopper seed:=3 sim_mode:=in_process num_envs:=4 num_threads:=1 \
    total_env_steps:=6000 num_trajectories:=2 plot:=false output_dir:="$out/$name" "$@" > "$out/$name.log" 2>&1
  if [ ! -s "$out/$name/checkpoint.ck" ]; then  # roslaunch exits 0 whatever the trainer did
    echo "bitwise_check: session $name wrote no checkpoint (a stale build?): see $out/$name.log" >&2
    exit 1
  fi
  echo "$(fingerprint_columns < "$out/$name/progress.csv" | md5sum | cut -c1-12)" \
       "$(checkpoint_fingerprint "$out/$name/checkpoint.ck") $name"
}
for a in ppo gail gail_vr gail_gp wgail bc; do run $a algo:=$a; done
run gail_vr_warm_start algo:=gail_vr params:="$out/warm_start.yaml"
run gail_scaled algo:=gail params:="$out/scaled.yaml"
run gail_vr_scaled algo:=gail_vr params:="$out/scaled.yaml"
run gail_vr_centered_log algo:=gail_vr params:="$out/centered_log.yaml"
run airl algo:=airl
run dagger algo:=dagger
run mgail algo:=mgail
