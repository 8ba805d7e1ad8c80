# The training set: the YCB objects of the mirror that are not test objects (33), each kept or
# excluded with the reason, plus procedurally generated shapes (procedural_objects.h).
# The test objects (test_set.yaml) never appear here; the loader's CheckDisjoint enforces it.
# class: as in test_set.yaml; a procedural shape's class follows from its kind (box: box,
# cylinder: cylinder, sphere and ellipsoid: sphere_fruit; the off-centre kinds: hammer: flat_tool,
# weighted_bottle: cylinder, weighted_box: box, see the off_centre block).
name: training
description: "Other YCB objects of the mirror plus procedural boxes, cylinders, spheres, ellipsoids, and long procedural shapes with their mass off centre."
objects:
  - id: 012_strawberry
    use: true
    class: sphere_fruit
    why: "small fruit replica (45 mm), within the opening (45 x 45 x 46 mm, 0.018 kg)"
  - id: 026_sponge
    use: true
    class: box
    why: "only 19 mm thin but 79 mm across: graspable across its width (79 x 112 x 19 mm, 0.0062 kg)"
  - id: 028_skillet_lid
    use: true
    class: open_container
    why: "268 mm lid: too wide to span, but its top knob fits the hand; heavy (0.65 kg) (268 x 269 x 76 mm, 0.652 kg)"
  - id: 029_plate
    use: false
    class: open_container
    why: "too flat for this hand: 27 mm high, 260 mm wide; no direction fits the 140 mm opening except the rim lip, which the table blocks (260 x 261 x 27 mm, 0.279 kg)"
  - id: 030_fork
    use: true
    class: flat_tool
    why: "thin (16 mm) flat tool: a top-down pinch across its 27 mm width (198 x 27 x 16 mm, 0.034 kg)"
  - id: 031_spoon
    use: true
    class: flat_tool
    why: "thin (21 mm) flat tool: a top-down pinch across the handle (186 x 83 x 21 mm, 0.03 kg)"
  - id: 032_knife
    use: true
    class: flat_tool
    why: "thin (21 mm wide) flat tool: a top-down pinch across it (215 x 21 x 23 mm, 0.031 kg)"
  - id: 062_dice
    use: true
    class: box
    why: "17 mm cube: near the smallest width the closed fingers can hold (17 x 17 x 18 mm, 0.0052 kg)"
  - id: 063-a_marbles
    use: true
    class: sphere_fruit  # odd shape: a heap of marbles, closest to the spheres
    why: "heap of marbles within the opening; manifest mass 1 g replaced (docs/objects.md) (87 x 77 x 72 mm, 0.001 kg)"
  - id: 063-b_marbles
    use: true
    class: sphere_fruit
    why: "single 35 mm marble; manifest mass 1 g replaced (docs/objects.md) (35 x 35 x 34 mm, 0.001 kg)"
  - id: 065-a_cups
    use: true
    class: open_container
    why: "stacking cup: thin-walled, round, within the opening (its cavity is coarse in the collision hulls) (57 x 57 x 62 mm, 0.013 kg)"
  - id: 065-b_cups
    use: true
    class: open_container
    why: "stacking cup: thin-walled, round, within the opening (its cavity is coarse in the collision hulls) (61 x 61 x 64 mm, 0.014 kg)"
  - id: 065-c_cups
    use: true
    class: open_container
    why: "stacking cup: thin-walled, round, within the opening (its cavity is coarse in the collision hulls) (65 x 65 x 67 mm, 0.017 kg)"
  - id: 065-d_cups
    use: true
    class: open_container
    why: "stacking cup: thin-walled, round, within the opening (its cavity is coarse in the collision hulls) (71 x 71 x 69 mm, 0.019 kg)"
  - id: 065-e_cups
    use: true
    class: open_container
    why: "stacking cup: thin-walled, round, within the opening (its cavity is coarse in the collision hulls) (76 x 75 x 71 mm, 0.021 kg)"
  - id: 065-f_cups
    use: true
    class: open_container
    why: "stacking cup: thin-walled, round, within the opening (its cavity is coarse in the collision hulls) (81 x 81 x 72 mm, 0.026 kg)"
  - id: 065-g_cups
    use: true
    class: open_container
    why: "stacking cup: thin-walled, round, within the opening (its cavity is coarse in the collision hulls) (87 x 88 x 74 mm, 0.028 kg)"
  - id: 065-h_cups
    use: true
    class: open_container
    why: "stacking cup: thin-walled, round, within the opening (its cavity is coarse in the collision hulls) (92 x 92 x 75 mm, 0.031 kg)"
  - id: 065-i_cups
    use: true
    class: open_container
    why: "stacking cup: thin-walled, round, within the opening (its cavity is coarse in the collision hulls) (98 x 98 x 76 mm, 0.035 kg)"
  - id: 065-j_cups
    use: true
    class: open_container
    why: "stacking cup: thin-walled, round, within the opening (its cavity is coarse in the collision hulls) (102 x 103 x 76 mm, 0.038 kg)"
  - id: 070-a_colored_wood_blocks
    use: false
    class: box
    why: "too large for this hand: 141 x 141 x 165 mm, wider than the 140 mm opening in every direction and with no part to close on (142 x 141 x 165 mm, 0.0108 kg)"
  - id: 070-b_colored_wood_blocks
    use: true
    class: box
    why: "small 35 mm block; manifest mass checked against its volume (docs/objects.md) (35 x 35 x 26 mm, 0.0108 kg)"
  - id: 072-a_toy_airplane
    use: true
    class: flat_tool  # odd shape: the hand closes on thin wings or the long fuselage, closest to the flat tools
    why: "assembled toy airplane, 255 x 263 mm overall but wings and fuselage fit the opening; mass checked (docs/objects.md) (255 x 263 x 183 mm, 0.114 kg)"
  - id: 072-b_toy_airplane
    use: true
    class: box  # odd shape: a 59 mm thick part, closest to its bounding box
    why: "toy-airplane part within the opening; per-part mass copied in the manifest, checked (docs/objects.md) (120 x 182 x 59 mm, 0.114 kg)"
  - id: 072-c_toy_airplane
    use: true
    class: cylinder  # odd shape: a 31 x 31 x 67 mm round part, closest to a cylinder
    why: "toy-airplane part within the opening; per-part mass copied in the manifest, checked (docs/objects.md) (31 x 31 x 67 mm, 0.114 kg)"
  - id: 072-d_toy_airplane
    use: true
    class: cylinder
    why: "toy-airplane part within the opening; per-part mass copied in the manifest, checked (docs/objects.md) (31 x 31 x 66 mm, 0.114 kg)"
  - id: 072-e_toy_airplane
    use: true
    class: cylinder
    why: "toy-airplane part within the opening; per-part mass copied in the manifest, checked (docs/objects.md) (31 x 31 x 66 mm, 0.114 kg)"
  - id: 073-a_lego_duplo
    use: true
    class: box
    why: "duplo brick within the opening; per-brick mass copied in the manifest, checked (docs/objects.md) (64 x 32 x 24 mm, 0.0372 kg)"
  - id: 073-b_lego_duplo
    use: true
    class: box
    why: "duplo brick within the opening; per-brick mass copied in the manifest, checked (docs/objects.md) (37 x 37 x 43 mm, 0.0372 kg)"
  - id: 073-c_lego_duplo
    use: true
    class: box
    why: "duplo brick within the opening; per-brick mass copied in the manifest, checked (docs/objects.md) (34 x 65 x 24 mm, 0.0372 kg)"
  - id: 073-d_lego_duplo
    use: true
    class: box
    why: "duplo brick within the opening; per-brick mass copied in the manifest, checked (docs/objects.md) (54 x 56 x 43 mm, 0.0372 kg)"
  - id: 073-e_lego_duplo
    use: true
    class: box
    why: "duplo brick within the opening; per-brick mass copied in the manifest, checked (docs/objects.md) (69 x 100 x 43 mm, 0.0372 kg)"
  - id: 073-f_lego_duplo
    use: true
    class: box
    why: "duplo brick within the opening; per-brick mass copied in the manifest, checked (docs/objects.md) (37 x 37 x 43 mm, 0.0372 kg)"
procedural:
  count: 40        # number of generated shapes; `--procedural-count` style overrides replace it
  kinds: [box, cylinder, sphere, ellipsoid]   # cycled: proc_box_0000, proc_cylinder_0001, ...
  why: "shape variety the few non-test YCB objects lack; sizes within the hand's opening (closing dimension 30-110 mm), density 150-1000 kg/m^3"
off_centre:        # training only: long shapes with their mass off centre (docs/objects.md)
  count: 24        # replaced by the reproduce config's training.off_centre_objects
  kinds: [hammer, weighted_bottle, weighted_box]   # cycled: proc_hammer_0000, proc_weighted_bottle_0001, ...
  # Classes (from the test set's): a hammer is a flat_tool, as 048_hammer, 042_adjustable_wrench
  # and 035_power_drill are there; a lying bottle is a cylinder, as its bottles (021, 022); a
  # weighted box is a box.
  why: "the heavy or long test objects (bleach cleanser, windex bottle, drill, wrench, hammer) turn in the hand when held off their centre of mass; the rest of the training set is mostly light and centred, so the classifier never sees such a failure. Hammers (light handle, dense head) and lying bars with a dense end, 0.2-1.2 kg"
