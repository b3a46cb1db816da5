name: ""
robot_model_name: panda
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5754966436587352, 0.1057771030911858, -0.4213827618039767]
          orientation: [0, 0, 0.1202277845319155, 0.9927463320640109]
      id: Can1
    - primitive_poses:
        - position: [0.5868669069002901, 0.05952226974475319, -0.5313827618039768]
          orientation: [0, 0, 0.1202277845319155, 0.9927463320640109]
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      id: base
    - primitive_poses:
        - position: [0.9267486027788731, 0.1430712542191221, -0.1713827618039767]
          orientation: [0, 0, 0.1202277845319155, 0.9927463320640109]
      id: side_back
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
    - primitive_poses:
        - position: [0.6839759628655995, 0.08339340816600146, 0.3786172381960233]
          orientation: [-0.04603653922434611, 0.3801334744196207, 0.1110646533767514, 0.9170844134823222]
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      id: side_cap
    - primitive_poses:
        - orientation: [0, 0, 0.1202277845319155, 0.9927463320640109]
          position: [0.246985211021707, -0.02402671472961573, -0.2713827618039768]
      primitives:
        - dimensions: [0.04, 0.7, 0.6]
          type: box
      id: side_front
    - primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      id: side_left
      primitive_poses:
        - position: [0.670415891374659, -0.2803594261338299, -0.1713827618039767]
          orientation: [0, 0, 0.1202277845319155, 0.9927463320640109]
    - primitive_poses:
        - position: [0.5033179224259212, 0.3994039656233362, -0.1713827618039767]
          orientation: [0, 0, 0.1202277845319155, 0.9927463320640109]
      id: side_right
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
allowed_collision_matrix:
  entry_names: [panda_hand, panda_leftfinger, panda_link0, panda_link1, panda_link2, panda_link3, panda_link4, panda_link5, panda_link6, panda_link7, panda_rightfinger]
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
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]