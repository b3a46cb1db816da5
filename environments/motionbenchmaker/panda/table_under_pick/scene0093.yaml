allowed_collision_matrix:
  entry_values:
    - [false, true, false, false, false, true, true, false, true, true, true]
    - [true, false, false, false, false, true, true, false, true, true, true]
    - [false, false, false, true, true, true, true, false, false, false, false]
    - [false, false, true, false, true, true, true, false, false, false, false]
    - [false, false, true, true, false, true, true, false, true, false, false]
    - [true, true, true, true, true, false, true, true, true, true, true]
    - [true, true, true, true, true, true, false, true, true, true, true]
    - [false, false, false, false, false, true, true, false, true, false, false]
    - [true, true, false, false, true, true, true, true, false, true, true]
    - [true, true, false, false, false, true, true, false, true, false, true]
    - [true, true, false, false, false, true, true, false, true, true, false]
  entry_names: [panda_hand, panda_leftfinger, panda_link0, panda_link1, panda_link2, panda_link3, panda_link4, panda_link5, panda_link6, panda_link7, panda_rightfinger]
name: ""
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      id: Can1
      primitive_poses:
        - position: [0.7172824394411035, 0.5541661068441062, 0.3181619087300844]
          orientation: [0, 0, 0.2732443950758834, 0.9619446452679148]
    - primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      id: Cube
      primitive_poses:
        - position: [0.4490031048712672, 0.9014807951628352, 0.3681619087300843]
          orientation: [0, 0, 0.8370654357259186, 0.5471027840479132]
    - primitive_poses:
        - position: [1.077312856635093, 0.7938011966930211, 0.3681619087300843]
          orientation: [0, 0, 0.1950234654034209, 0.9807985766415246]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      id: Object1
    - primitive_poses:
        - position: [0.8999950086865234, 0.4929989382944018, 0.4181619087300844]
          orientation: [0, 0, 0.3560920510803807, 0.9344508821534535]
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      id: Object2
    - primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      id: Object3
      primitive_poses:
        - position: [0.476670103770885, 0.6528999178431544, 0.4181619087300844]
          orientation: [0, 0, 0.2114238834513177, 0.9773944656618245]
    - primitive_poses:
        - orientation: [0, 0, 0.07147761974622717, 0.9974422037769475]
          position: [0.6090076136323117, 0.2243928191653157, 0.4181619087300844]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object4
    - id: Object5
      primitive_poses:
        - position: [0.809114384412692, 0.8437816716797817, 0.4181619087300844]
          orientation: [0, 0, 0.106145880293145, 0.9943505680074776]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.2732443950758835, 0.9619446452679148]
          position: [0.8077745889970949, 1.630646465743518, -0.1318380912699157]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_front
      primitive_poses:
        - position: [0.04216708798978882, 1.157523696896628, -0.1318380912699157]
          orientation: [0, 0, 0.2732443950758835, 0.9619446452679148]
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.701450930152332, 0.1844989638408295, -0.1318380912699157]
          orientation: [0, 0, 0.2732443950758835, 0.9619446452679148]
    - id: table_leg_right_front
      primitive_poses:
        - position: [0.9358434291450257, -0.2886238050060608, -0.1318380912699157]
          orientation: [0, 0, 0.2732443950758835, 0.9619446452679148]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      id: table_top
      primitive_poses:
        - position: [0.8718090090710605, 0.6710113303687288, 0.2181619087300843]
          orientation: [0, 0, 0.2732443950758835, 0.9619446452679148]
robot_model_name: panda
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
    twist: []