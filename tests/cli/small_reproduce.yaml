# A reduced reproduction for the shell tests: the config of the shared small run
# (tests/cli/train_small_run.sh, trained once per ctest run), which cli_kill_resume, cli_replay,
# cli_sweep, ReportBrowser and cluster_reproduce_array copy and resume. Keys as in
# assets/configs/reproduce.yaml; about 90 s a run on the shared 2-core machine.
#
# Every method row on, and a stable threshold above a few of this small model's initial estimates (they
# run from 0.52 to 0.94; 3 of the 42 test grasps are below 0.65), so that some trials adapt and
# execute corrections, in the "with" branch and the other rows (replay.sh replays one), while most
# are lifted at once and stay cheap: the 42 test trials take about 100 s of CPU, against 500 s
# with a threshold of 0.999, which adapts every grasp. Should a change of the model lift every
# estimate above the threshold, replay.sh says so: raise it.
base_seed: 2016
test: {seeds: 1, methods: [random, naive, oracle, replan, paper+replan, vision, test_lift],
       replan_attempts: 2, ceiling_depth: 1}  # single actions: the ceiling costs 4 tries a failure
# No off-centre shapes: the thresholds above were chosen on this small model's estimates.
training: {ycb_objects: 3, procedural_objects: 3, off_centre_objects: 0, exploration_placements: 1,
           exploration_grasps: 3, experience_placements: 2, holdout_every: 3}
prototypes: {count: 2}
adaption: {stable_threshold: 0.65, samples: 20, max_iterations: 3, contact_threshold: 0.02}
actions: {approach_step_m: 0.011, lateral_step_m: 0.008}
# cli_sweep's sweep (tests/cli/sweep.sh): two levels on four test objects that this small model
# lifts at both (so that no trial runs the action set's ceiling, which costs 5-20 s of CPU a
# failed trial); the master chef can adapts at 10 mm / 2 deg (initial estimate 0.53) and runs the
# method rows. The sweep block is left out of the config hash: it does not change the small run.
sweep:
  calibration_levels: [[0.0, 0.0], [0.010, 2.0]]
  objects: [002_master_chef_can, 007_tuna_fish_can, 009_gelatin_box, 036_wood_block]
