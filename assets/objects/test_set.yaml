# The 42 test objects of the paper reproduction (BRIEF.md, fixed; the paper's section IV).
# Every one has a built-in stand-in (stand_ins.tsv) for runs without a YCB directory.
# Sizes quoted are the YCB bounding box (manifest.tsv) and the published mass.
# class: the shape class of the per-class tables (object_set.h): box, cylinder, sphere_fruit,
# flat_tool or open_container; bottles count as cylinders.
name: test
description: "The paper's 42 YCB test objects; never used for training."
objects:
  - id: 002_master_chef_can
    use: true
    class: cylinder
    why: "paper test object (102 x 102 x 140 mm, 0.414 kg; upright can)"
  - id: 003_cracker_box
    use: true
    class: box
    why: "paper test object (72 x 164 x 213 mm, 0.411 kg; box)"
  - id: 004_sugar_box
    use: true
    class: box
    why: "paper test object (50 x 94 x 176 mm, 0.514 kg; box)"
  - id: 005_tomato_soup_can
    use: true
    class: cylinder
    why: "paper test object (68 x 68 x 102 mm, 0.349 kg; upright can)"
  - id: 006_mustard_bottle
    use: true
    class: cylinder  # a bottle: cylinder, though it is simulated as a box of its size
    why: "paper test object (97 x 67 x 191 mm, 0.603 kg; flattened bottle: box of its size)"
  - id: 007_tuna_fish_can
    use: true
    class: cylinder
    why: "paper test object (86 x 86 x 34 mm, 0.171 kg; flat can)"
  - id: 008_pudding_box
    use: true
    class: box
    why: "paper test object (138 x 129 x 39 mm, 0.187 kg; box)"
  - id: 009_gelatin_box
    use: true
    class: box
    why: "paper test object (89 x 101 x 30 mm, 0.097 kg; box)"
  - id: 010_potted_meat_can
    use: true
    class: box  # a rectangular can: box by its shape
    why: "paper test object (102 x 60 x 84 mm, 0.37 kg; rectangular can)"
  - id: 011_banana
    use: true
    class: sphere_fruit  # fruit, though curved and long
    why: "paper test object (109 x 178 x 37 mm, 0.066 kg; curved fruit: flat box of its size)"
  - id: 013_apple
    use: true
    class: sphere_fruit
    why: "paper test object (75 x 75 x 72 mm, 0.068 kg; round fruit)"
  - id: 014_lemon
    use: true
    class: sphere_fruit
    why: "paper test object (61 x 59 x 53 mm, 0.029 kg; round fruit)"
  - id: 015_peach
    use: true
    class: sphere_fruit
    why: "paper test object (62 x 63 x 59 mm, 0.033 kg; round fruit)"
  - id: 016_pear
    use: true
    class: sphere_fruit
    why: "paper test object (66 x 100 x 66 mm, 0.049 kg; pear lying along y)"
  - id: 017_orange
    use: true
    class: sphere_fruit
    why: "paper test object (72 x 74 x 71 mm, 0.047 kg; round fruit)"
  - id: 018_plum
    use: true
    class: sphere_fruit
    why: "paper test object (57 x 55 x 53 mm, 0.025 kg; round fruit)"
  - id: 019_pitcher_base
    use: true
    class: open_container
    why: "paper test object (149 x 145 x 242 mm, 0.178 kg; upright pitcher (handle ignored))"
  - id: 021_bleach_cleanser
    use: true
    class: cylinder
    why: "paper test object (102 x 68 x 251 mm, 1.131 kg; flat bottle)"
  - id: 022_windex_bottle
    use: true
    class: cylinder
    why: "paper test object (83 x 95 x 270 mm, 1.022 kg; flat bottle)"
  - id: 024_bowl
    use: true
    class: open_container
    why: "paper test object (162 x 161 x 55 mm, 0.147 kg; bowl as a solid disc (cavity ignored))"
  - id: 025_mug
    use: true
    class: open_container
    why: "paper test object (117 x 93 x 81 mm, 0.118 kg; mug as a solid cylinder (handle, cavity ignored))"
  - id: 033_spatula
    use: true
    class: flat_tool
    why: "paper test object (306 x 125 x 33 mm, 0.0515 kg; flat tool)"
  - id: 035_power_drill
    use: true
    class: flat_tool  # odd shape: a hand tool lying on its side (57 mm high), closest to the flat tools
    why: "paper test object (184 x 188 x 57 mm, 0.895 kg; drill as its bounding box)"
  - id: 036_wood_block
    use: true
    class: box
    why: "paper test object (104 x 104 x 206 mm, 0.729 kg; box)"
  - id: 037_scissors
    use: true
    class: flat_tool
    why: "paper test object (96 x 202 x 16 mm, 0.082 kg; flat tool)"
  - id: 038_padlock
    use: true
    class: flat_tool
    why: "paper test object (67 x 68 x 29 mm, 0.208 kg; padlock body)"
  - id: 040_large_marker
    use: true
    class: flat_tool
    why: "paper test object (21 x 121 x 19 mm, 0.0158 kg; marker lying along y)"
  - id: 042_adjustable_wrench
    use: true
    class: flat_tool
    why: "paper test object (125 x 181 x 15 mm, 0.252 kg; flat tool)"
  - id: 043_phillips_screwdriver
    use: true
    class: flat_tool
    why: "paper test object (195 x 107 x 36 mm, 0.097 kg; tool as its bounding box)"
  - id: 044_flat_screwdriver
    use: true
    class: flat_tool
    why: "paper test object (162 x 157 x 35 mm, 0.0984 kg; tool as its bounding box)"
  - id: 048_hammer
    use: true
    class: flat_tool
    why: "paper test object (182 x 333 x 33 mm, 0.665 kg; tool as its bounding box)"
  - id: 050_medium_clamp
    use: true
    class: flat_tool
    why: "paper test object (89 x 77 x 26 mm, 0.059 kg; flat clamp)"
  - id: 051_large_clamp
    use: true
    class: flat_tool
    why: "paper test object (120 x 171 x 39 mm, 0.125 kg; flat clamp)"
  - id: 052_extra_large_clamp
    use: true
    class: flat_tool
    why: "paper test object (210 x 164 x 36 mm, 0.202 kg; flat clamp)"
  - id: 053_mini_soccer_ball
    use: true
    class: sphere_fruit
    why: "paper test object (128 x 128 x 126 mm, 0.123 kg; ball)"
  - id: 054_softball
    use: true
    class: sphere_fruit
    why: "paper test object (95 x 96 x 95 mm, 0.191 kg; ball)"
  - id: 055_baseball
    use: true
    class: sphere_fruit
    why: "paper test object (73 x 74 x 73 mm, 0.138 kg; ball)"
  - id: 056_tennis_ball
    use: true
    class: sphere_fruit
    why: "paper test object (67 x 67 x 66 mm, 0.058 kg; ball)"
  - id: 057_racquetball
    use: true
    class: sphere_fruit
    why: "paper test object (56 x 56 x 56 mm, 0.041 kg; ball)"
  - id: 058_golf_ball
    use: true
    class: sphere_fruit
    why: "paper test object (43 x 43 x 42 mm, 0.046 kg; ball)"
  - id: 061_foam_brick
    use: true
    class: box
    why: "paper test object (53 x 78 x 51 mm, 0.028 kg; brick)"
  - id: 077_rubiks_cube
    use: true
    class: box
    why: "paper test object (76 x 76 x 58 mm, 0.094 kg; cube)"
