# Object materials: friction and density. Read by grasp::sim::MaterialTable (material_table.h).
#
# A "material" here is a class of whole objects (surface + build), not a pure substance.
# Every material has:
#   friction                  Coulomb friction coefficient [-] of the object's surface against the
#                             finger pads and the table (one value; Bullet combines it with the
#                             other body's coefficient by multiplication).
#   density_kg_m3             effective bulk density [kg/m^3] = mass / enclosed volume of a whole
#                             object of this class (hollowness and contents included). Used only to
#                             make up a mass when the published mass is implausible (below).
#   plausible_density_kg_m3   [min, max] [kg/m^3]: a YCB object whose published mass divided by its
#                             collision volume falls outside this range has an implausible mass;
#                             its mass is then replaced by volume x density_kg_m3 (docs/objects.md
#                             lists every replacement).
# Friction values are typical dry values against rubber/silicone pads (0.4 - 1.0); they are a
# modelling choice, not measurements of the YCB objects.

default_material: plastic

materials:
  cardboard:             # printed cardboard boxes with dry food inside
    friction: 0.6
    density_kg_m3: 300
    plausible_density_kg_m3: [80, 1200]
  metal_can:             # tin-plate food cans, full
    friction: 0.45
    density_kg_m3: 900
    plausible_density_kg_m3: [150, 1500]
  plastic:               # moulded plastic items and bottles, solid or hollow, full or empty
    friction: 0.5        # (up to 2000: dense tools like the drill, whose hulls are tight)
    density_kg_m3: 400
    plausible_density_kg_m3: [40, 2000]
  hollow_toy_plastic:    # thin-walled toy parts (duplo bricks, toy-airplane parts): mostly air
    friction: 0.5
    density_kg_m3: 250
    plausible_density_kg_m3: [80, 500]
  toy_assembly:          # an assembled toy whose few convex hulls enclose much air (072-a airplane)
    friction: 0.5
    density_kg_m3: 100
    plausible_density_kg_m3: [20, 500]
  wood:                  # solid hardwood blocks
    friction: 0.6
    density_kg_m3: 650
    plausible_density_kg_m3: [300, 1000]
  wood_set:              # a scanned stack of small wooden blocks (gaps between blocks)
    friction: 0.6
    density_kg_m3: 450
    plausible_density_kg_m3: [200, 1000]
  steel:                 # solid or near-solid metal tools and locks
    friction: 0.4
    density_kg_m3: 3000
    plausible_density_kg_m3: [300, 8000]
  glass:                 # solid glass marbles
    friction: 0.35
    density_kg_m3: 2500
    plausible_density_kg_m3: [1500, 2700]
  glass_pile:            # a scanned heap of marbles: glass plus the voids between them
    friction: 0.35
    density_kg_m3: 1500
    plausible_density_kg_m3: [900, 2700]
  rubber:                # balls and rubber-coated items (up to 2000: the golf ball's hulls are
    friction: 0.9        # 37% smaller than the ball, which pushes its implied density to 1790)
    density_kg_m3: 300
    plausible_density_kg_m3: [50, 2000]
  leather_ball:          # stitched balls with a cork/yarn core
    friction: 0.7
    density_kg_m3: 700
    plausible_density_kg_m3: [300, 1200]
  foam:                  # sponge and foam brick
    friction: 0.9
    density_kg_m3: 40
    plausible_density_kg_m3: [10, 300]
  fruit_replica:         # YCB fruit are hollow plastic replicas
    friction: 0.55
    density_kg_m3: 250
    plausible_density_kg_m3: [50, 800]
  procedural:            # generated training shapes (their density is drawn, see procedural_objects.h)
    friction: 0.6
    density_kg_m3: 500
    plausible_density_kg_m3: [150, 1000]

# Material of each object: an exact id, or an id prefix ending in '-' or '_' (covers a family).
# Objects not listed get default_material.
objects:
  002_master_chef_can: metal_can
  003_cracker_box: cardboard
  004_sugar_box: cardboard
  005_tomato_soup_can: metal_can
  006_mustard_bottle: plastic
  007_tuna_fish_can: metal_can
  008_pudding_box: cardboard
  009_gelatin_box: cardboard
  010_potted_meat_can: metal_can
  011_banana: fruit_replica
  012_strawberry: fruit_replica
  013_apple: fruit_replica
  014_lemon: fruit_replica
  015_peach: fruit_replica
  016_pear: fruit_replica
  017_orange: fruit_replica
  018_plum: fruit_replica
  019_pitcher_base: plastic
  021_bleach_cleanser: plastic
  022_windex_bottle: plastic
  024_bowl: plastic
  025_mug: plastic
  026_sponge: foam
  028_skillet_lid: steel
  029_plate: plastic
  030_fork: plastic
  031_spoon: plastic
  032_knife: plastic
  033_spatula: plastic
  035_power_drill: plastic
  036_wood_block: wood
  037_scissors: steel
  038_padlock: steel
  040_large_marker: plastic
  042_adjustable_wrench: steel
  043_phillips_screwdriver: plastic
  044_flat_screwdriver: plastic
  048_hammer: steel
  050_medium_clamp: plastic
  051_large_clamp: plastic
  052_extra_large_clamp: plastic
  053_mini_soccer_ball: rubber
  054_softball: leather_ball
  055_baseball: leather_ball
  056_tennis_ball: rubber
  057_racquetball: rubber
  058_golf_ball: rubber
  061_foam_brick: foam
  062_dice: plastic
  063-a_marbles: glass_pile
  063-b_marbles: glass
  065-: plastic
  070-a_colored_wood_blocks: wood_set
  070-b_colored_wood_blocks: wood
  072-a_toy_airplane: toy_assembly
  072-: hollow_toy_plastic
  073-: hollow_toy_plastic
  077_rubiks_cube: plastic
  proc_: procedural
