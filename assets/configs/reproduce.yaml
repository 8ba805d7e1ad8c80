# grasp reproduce: the paper's experiment (docs/experiment.md). Every value with its meaning.
# `grasp reproduce --quick` applies the `quick:` block on top (same keys).

base_seed: 2016            # every trial's seed is DeriveSeed(base_seed, stage:object, index)

test:
  seeds: 5                 # paired trials per test object (42 x 5 = 210); the paper ran 1
  methods: [random, naive, oracle, replan, paper+replan, vision, vision+replan, vision_random,
            vision_random+replan, test_lift, test_lift_halfway, test_lift_random]
                           # the method rows beside the paper's ("with", which always runs), each
                           # from the identical state after the initial grasp (docs/experiment.md,
                           # "Method rows"): random = the paper's loop choosing a random action;
                           # naive = eq. 5 with the naive predictor; oracle = every action tried
                           # physically; replan = re-plan when no pad is in contact (retract, new
                           # view, new plan, new grasp); paper+replan = the paper's loop, and the
                           # re-plan when it stops on lost contact; vision = the loop guided by
                           # the single view (docs/vision.md): the estimate with the grasp's shape
                           # context, A plus moves toward the view's centroid and a deeper
                           # approach; vision_random = that loop choosing at random among the
                           # same actions; +replan = and the re-plan on lost contact;
                           # test_lift = lift 1.5 cm, sense the turn, regrasp toward the centre of
                           # mass the wrist's load gives (docs/test_lift.md); test_lift_halfway =
                           # regrasp halfway to the end the turn sank to (Feng et al.'s fixed
                           # rule); test_lift_random = regrasp at random between the object's ends.
                           # The test-lift rows lift before they decide, unlike the paper's
  replan_attempts: 2       # re-plans per re-planning row and trial, at most (each draws a new
                           # calibration error of the hand, as a real arm placed again would)
  ceiling_depth: 2         # the action set's ceiling: on every trial whose branch without
                           # corrections fails, every sequence of 1 to this many actions is tried
                           # physically from the identical state (4 + 16 tries at 2; 0: none)

test_lift:                 # the test lift (docs/test_lift.md): the experience's (the turn detector's
                           # examples) and the test-lift rows'
  height_m: 0.015          # lift along +z_W [m]: 1-2 cm, enough to take the weight off the table
  pause_s: 0.5             # pause at the top [s]; the wrist is read over its second half
  rest_window_s: 0.1       # still hold before the lift [s]
  force_noise_n: 0.1       # wrist sensor: per-axis stddev of a mean force reading [N] (the class of
                           # a Robotiq FT 300 or an ATI Mini45: about 0.1 N, 0.005 N m of noise)
  torque_noise_n_m: 0.005  # ... of a mean torque reading [N m]
  force_bias_n: 0.5        # per-axis stddev of an offset common to a test lift's readings: the
                           # tare's drift [N]
  torque_bias_n_m: 0.02    # ... of torque [N m]
  max_regrasps: 2          # regrasps per trial of a test-lift row, at most
  rotation_label_deg: 3.0  # the truth's classes, the detector's labels: a rotation when the object
                           # turned at least this in the hand from rest to the top [deg]
  translation_label_m: 0.005  # else a translation when it moved this far in the hand, or was no
                           # longer held [m]; else no slip
  min_force_n: 0.5         # below this load the wrist cannot tell a lever (the object stayed on the
                           # table or weighs < 50 g) [N]: the regrasp goes to the view's centroid
  regrasp_margin_m: 0.01   # a regrasp stays this far inside the object's ends from the view [m]

training:
  ycb_objects: -1          # how many of the training set's YCB objects to use (-1 = all)
  procedural_objects: 40   # procedural shapes added to them (assets/objects/training_set.yaml)
  off_centre_objects: 24   # long procedural shapes with their mass off centre added too (hammers,
                           # weighted bottles and boxes: training_set.yaml's off_centre block):
                           # held away from the centre of mass they turn when lifted, as the heavy
                           # test tools and bottles do (docs/objects.md, "Off-centre training shapes")
  exploration_placements: 2  # random placements per training object for prototype learning
  exploration_grasps: 6    # candidate grasps executed per placement, each from the identical state
  experience_placements: 4 # planned grasps per training object: classifier + predictor experience
  holdout_every: 5         # every n-th training object (by key order) is held out to evaluate
                           # the classifier on unseen objects; the final model uses all of them

prototypes:
  count: 8                 # K, the number of prototypes the dictionary is clustered into

adaption:
  stable_threshold: 0.5    # p(stable) above which a grasp is lifted (paper: 0.5)
  samples: 100             # m, samples of the predicted reading per action (eq. 4)
  max_iterations: 5        # cap on corrective actions per trial
  contact_threshold: 0.02  # a pad is in contact if one taxel exceeds this (normalised counts)
  predictor: residual      # g(x, alpha) of the "with" branch: residual | shift (docs/prediction.md)

actions:
  approach_step_m: 0.011   # +/- translation along the approach axis z_H (paper: 11 mm)
  lateral_step_m: 0.008    # +/- translation along y_H, perpendicular to approach and pad normals (8 mm)

sweep:                     # grasp sweep (docs/experiment.md, "Sweep"): the test trials again at
                           # each level of uncertainty, with the models trained once. Left out of
                           # the run's config hash: editing this block never retrains (each
                           # level's own hash carries its settings).
  # The hand's calibration error per level, [translation_stddev_m, rotation_stddev_deg]: replaces
  # scene.yaml's calibration_error (per-axis standard deviations of the hand's placement error).
  # The levels are issue 27's; what each stands for, and the published figures beside it:
  #   0             no error: the hand goes where the planner put it
  #   2 mm / 0.5    a good industrial calibration: flange-based hand-eye calibration with an
  #                 industrial 3D scanner converges below 0.28 mm / 0.25 deg on UR5/UR10, Franka
  #                 and AUBO arms (arXiv 2407.16041), and Zivid's hand-eye guide expects residuals
  #                 below a millimetre (small arms) to millimetres (large ones) and below a
  #                 degree; the arm's absolute accuracy comes on top
  #   5 mm / 1      what board-based hand-eye tools (AX = XB solvers, e.g. easy_handeye, OpenCV)
  #                 promise on a research arm; six such algorithms are compared on a UR5e by
  #                 Enebuse et al., PLOS ONE 17(10) e0273261 (2022)
  #   10 mm / 2     a typical lab setup with a consumer depth camera of the RealSense class (its
  #                 depth error: Carfagni et al., Sensors 19(3) 489, 2019)
  #   20 mm / 5     a bad calibration: an uncalibrated arm and sensor are off by 14.6 mm and
  #                 4.05 deg on average in SCALAR's simulation (arXiv 1803.00747)
  calibration_levels:
    - [0.0, 0.0]
    - [0.002, 0.5]
    - [0.005, 1.0]
    - [0.010, 2.0]
    - [0.020, 5.0]
  depth_noise_scales: [1.0] # factors on camera.yaml's depth-noise sigmas (sigma_constant_m,
                           # sigma_quadratic_per_m; dropout unchanged); every calibration level
                           # runs at every scale, e.g. [1.0, 2.0]
  ceiling_depth: 1         # the action set's ceiling in the sweep's trials (default:
                           # test.ceiling_depth): single actions only, since a level costs a test
                           # stage and pairs multiply the ceiling's tries by 5 on every failure
  # objects: [...]         # the test objects swept (default: every test object)
  # seeds: 5               # seeds per object, the test stage's first ones (default: test.seeds)

quick:                     # a small but real run (tests, CI): fewer objects and seeds
  test:
    seeds: 1
    methods: [replan, paper+replan, vision, vision_random, test_lift, test_lift_random]
                           # the re-plans act only on grasps with no pad in contact, the vision
                           # rows on those the vision classifier predicts unstable; the test-lift
                           # rows test-lift every grasp
    ceiling_depth: 1
  training:
    ycb_objects: 8
    procedural_objects: 12
    off_centre_objects: 4  # one or two of each off-centre kind
    exploration_placements: 1
    exploration_grasps: 5
    experience_placements: 3
  prototypes:
    count: 4
  adaption:
    samples: 50
    max_iterations: 3
  sweep:
    calibration_levels:    # none, and a typical lab setup
      - [0.0, 0.0]
      - [0.010, 2.0]
    objects: [003_cracker_box, 005_tomato_soup_can, 013_apple, 024_bowl, 035_power_drill,
              048_hammer]      # one of each class and two heavy tools: a sweep in seconds (CI)
