# A reduced reproduction for the shell tests of tests/cli (kill_resume.sh, replay.sh): keys as in
# assets/configs/reproduce.yaml, small enough for about half a minute a run on 2 cores.
base_seed: 2016
test: {seeds: 1, baselines: false}
training: {ycb_objects: 3, procedural_objects: 3, exploration_placements: 1, exploration_grasps: 3,
           experience_placements: 2, holdout_every: 3}
prototypes: {count: 2}
adaption: {stable_threshold: 0.5, samples: 20, max_iterations: 3, contact_threshold: 0.02}
actions: {approach_step_m: 0.011, lateral_step_m: 0.008}
