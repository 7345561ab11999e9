# The preference issue's evidence (items 3 and 4): which report judges which policy file, and
# the commands that make them. `python -m sesn.training.preference_standing` renders the
# standing (docs/preference/standing/README.md and the block in docs/learning.md) from the
# reports' results.json; with --make it first trains every run whose file is missing, then
# runs every report command in order (each goes on from its own cache, so a killed --make
# resumes).
#
# The runs of the stored reports were lost with a machine's restart (docs/learning.md, What
# was tried 51); their reports stand on their stored results. Seeds 0 and 2 were trained by
# these commands with the code of item 40 (2026-12-24), the five fixed-w runs with the
# shipped recipe at the shipped commit 8ac92f9 (item 40). Training is not bit-reproducible
# (item 40: a fixed-w run trained again returned -1032 against -1103), and today's code
# trains through today's filter, so runs made again are new runs and every report of them is
# made again (--make does both). On 2026-12-25 seeds 0 and 2 were trained again by these
# commands (What was tried 52; docs/preference/retrained-seeds), so the files at their paths
# are not the ones the stored seed reports measured, and the standing says so ("changed").

train:
  - makes: /work/runs/seeds26/box-s0/snapshots/policy_001000000.pt
    command: sesn train --config factory-teacher-people --seed 0 --out /work/runs/seeds26/box-s0 --shield box --max-minutes 100 --no-progress
  - makes: /work/runs/seeds26/box-s2/snapshots/policy_001000000.pt
    command: sesn train --config factory-teacher-people --seed 2 --out /work/runs/seeds26/box-s2 --shield box --max-minutes 100 --no-progress
  - makes: /work/runs/fixw1m/fixw-0/snapshots/policy_001000000.pt
    command: sesn train --method td3 --config factory-teacher-people --shield box --seed 0 --baseline-preference 1,0,0 --out /work/runs/fixw1m/fixw-0 --no-progress
  - makes: /work/runs/fixw1m/fixw-1/snapshots/policy_001000000.pt
    command: sesn train --method td3 --config factory-teacher-people --shield box --seed 0 --baseline-preference 0,1,0 --out /work/runs/fixw1m/fixw-1 --no-progress
  - makes: /work/runs/fixw1m/fixw-2/snapshots/policy_001000000.pt
    command: sesn train --method td3 --config factory-teacher-people --shield box --seed 0 --baseline-preference 0,0,1 --out /work/runs/fixw1m/fixw-2 --no-progress
  - makes: /work/runs/fixw1m/fixw-3/snapshots/policy_001000000.pt
    command: sesn train --method td3 --config factory-teacher-people --shield box --seed 0 --baseline-preference 0.3333333333,0.3333333333,0.3333333334 --out /work/runs/fixw1m/fixw-3 --no-progress
  - makes: /work/runs/fixw1m/fixw-4/snapshots/policy_001000000.pt
    command: sesn train --method td3 --config factory-teacher-people --shield box --seed 0 --baseline-preference 0.55,0.35,0.1 --out /work/runs/fixw1m/fixw-4 --no-progress

reports:
  - python -m sesn.training.preference_report src/sesn/weights/sesn_default.pt --labels shipped --out docs/preference/shipped --episodes 100 --edge-episodes 100 --grid-episodes 20 --waypoints on --jobs 2
  - python -m sesn.training.preference_report /work/runs/seeds26/box-s0/snapshots/policy_001000000.pt /work/runs/seeds26/box-s2/snapshots/policy_000900000.pt --labels seed0-again-1m,seed2-again-900k --out docs/preference/retrained-seeds --episodes 100 --edge-episodes 100 --grid-episodes 20 --waypoints on --jobs 2
  - python -m sesn.training.one_vs_many --sesn src/sesn/weights/sesn_default.pt --fixed /work/runs/fixw1m/fixw-0/snapshots/policy_000200000.pt /work/runs/fixw1m/fixw-1/snapshots/policy_000200000.pt /work/runs/fixw1m/fixw-2/snapshots/policy_000200000.pt /work/runs/fixw1m/fixw-3/snapshots/policy_000200000.pt /work/runs/fixw1m/fixw-4/snapshots/policy_000200000.pt --out docs/preference/one-vs-many-fixw1m/200k --episodes 10 --grid-step 0.1 --waypoints on
  - python -m sesn.training.one_vs_many --sesn /work/runs/seeds26/box-s0/snapshots/policy_001000000.pt --fixed /work/runs/fixw1m/fixw-0/snapshots/policy_000200000.pt /work/runs/fixw1m/fixw-1/snapshots/policy_000200000.pt /work/runs/fixw1m/fixw-2/snapshots/policy_000200000.pt /work/runs/fixw1m/fixw-3/snapshots/policy_000200000.pt /work/runs/fixw1m/fixw-4/snapshots/policy_000200000.pt --out docs/preference/one-vs-many-fixw1m/200k-seed0-again --episodes 10 --grid-step 0.1 --waypoints on
  - python -m sesn.training.one_vs_many --sesn /work/runs/seeds26/box-s2/snapshots/policy_000900000.pt --fixed /work/runs/fixw1m/fixw-0/snapshots/policy_000200000.pt /work/runs/fixw1m/fixw-1/snapshots/policy_000200000.pt /work/runs/fixw1m/fixw-2/snapshots/policy_000200000.pt /work/runs/fixw1m/fixw-3/snapshots/policy_000200000.pt /work/runs/fixw1m/fixw-4/snapshots/policy_000200000.pt --out docs/preference/one-vs-many-fixw1m/200k-seed2-again --episodes 10 --grid-step 0.1 --waypoints on
  - python -m sesn.training.one_vs_many --sesn src/sesn/weights/sesn_default.pt --fixed /work/runs/fixw1m/fixw-0/snapshots/policy_001000000.pt /work/runs/fixw1m/fixw-1/snapshots/policy_001000000.pt /work/runs/fixw1m/fixw-2/snapshots/policy_001000000.pt /work/runs/fixw1m/fixw-3/snapshots/policy_001000000.pt /work/runs/fixw1m/fixw-4/snapshots/policy_001000000.pt --out docs/preference/one-vs-many-fixw1m/1m --episodes 10 --grid-step 0.1 --waypoints on
  - python -m sesn.training.one_vs_many --sesn /work/runs/seeds26/box-s0/snapshots/policy_001000000.pt --fixed /work/runs/fixw1m/fixw-0/snapshots/policy_001000000.pt /work/runs/fixw1m/fixw-1/snapshots/policy_001000000.pt /work/runs/fixw1m/fixw-2/snapshots/policy_001000000.pt /work/runs/fixw1m/fixw-3/snapshots/policy_001000000.pt /work/runs/fixw1m/fixw-4/snapshots/policy_001000000.pt --out docs/preference/one-vs-many-fixw1m/1m-seed0-again --episodes 10 --grid-step 0.1 --waypoints on
  - python -m sesn.training.one_vs_many --sesn /work/runs/seeds26/box-s2/snapshots/policy_000900000.pt --fixed /work/runs/fixw1m/fixw-0/snapshots/policy_001000000.pt /work/runs/fixw1m/fixw-1/snapshots/policy_001000000.pt /work/runs/fixw1m/fixw-2/snapshots/policy_001000000.pt /work/runs/fixw1m/fixw-3/snapshots/policy_001000000.pt /work/runs/fixw1m/fixw-4/snapshots/policy_001000000.pt --out docs/preference/one-vs-many-fixw1m/1m-seed2-again --episodes 10 --grid-step 0.1 --waypoints on
  - python -m sesn.training.edge_spread src/sesn/weights/sesn_default.pt /work/runs/seeds26/box-s0/snapshots/policy_001000000.pt /work/runs/seeds26/box-s2/snapshots/policy_000900000.pt --labels shipped,seed0-again-1m,seed2-again-900k --out docs/preference/edge-spread-retrained --maps 20 --episodes 20 --waypoints on --jobs 2

# Records, not made again: seeds 0 and 2 of What was tried 40 (their files are lost), by
# `python -m sesn.training.preference_report <seed 0 at 1M> <seed 2 at 1M> --labels
# seed0-1m,seed2-1m --out docs/preference/corner-seeds ...`, the same one_vs_many commands as
# above with --out .../200k-seed0, 1m-seed0, ..., and the edge spread of the shipped file and
# both in docs/preference/edge-spread (whose shipped parts docs/preference/edge-spread-retrained
# reuses).

# One row per policy file: its label in the preference report, the report's directory, the
# one-vs-many comparisons at equal total env steps (five of 200k) and at equal steps per
# policy (five of 1M), and its label's edge spread (context, not a target). A comparison
# not made yet reads "not measured".
files:
  - label: shipped
    report: docs/preference/shipped
    equal_total: docs/preference/one-vs-many-fixw1m/200k
    equal_each: docs/preference/one-vs-many-fixw1m/1m
    edge_spread: docs/preference/edge-spread-retrained
  - label: seed0-1m
    report: docs/preference/corner-seeds
    equal_total: docs/preference/one-vs-many-fixw1m/200k-seed0
    equal_each: docs/preference/one-vs-many-fixw1m/1m-seed0
    edge_spread: docs/preference/edge-spread
  - label: seed2-1m
    report: docs/preference/corner-seeds
    equal_total: docs/preference/one-vs-many-fixw1m/200k-seed2
    equal_each: docs/preference/one-vs-many-fixw1m/1m-seed2
    edge_spread: docs/preference/edge-spread
  - label: seed0-again-1m
    report: docs/preference/retrained-seeds
    equal_total: docs/preference/one-vs-many-fixw1m/200k-seed0-again
    equal_each: docs/preference/one-vs-many-fixw1m/1m-seed0-again
    edge_spread: docs/preference/edge-spread-retrained
  - label: seed2-again-900k
    report: docs/preference/retrained-seeds
    equal_total: docs/preference/one-vs-many-fixw1m/200k-seed2-again
    equal_each: docs/preference/one-vs-many-fixw1m/1m-seed2-again
    edge_spread: docs/preference/edge-spread-retrained
