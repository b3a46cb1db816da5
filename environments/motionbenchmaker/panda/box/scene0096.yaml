robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.3670636988938967, 0.4641684421880006, -0.4059213995059397]
          orientation: [0, 0, 0.45253619635913, 0.8917460350261227]
      id: Can1
    - id: base
      primitive_poses:
        - orientation: [0, 0, 0.4525361963591301, 0.8917460350261227]
          position: [0.4111136645351495, 0.4319441351124237, -0.5159213995059397]
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      primitive_poses:
        - position: [0.6177613582245169, 0.7144272862787635, -0.1559213995059397]
          orientation: [0, 0, 0.4525361963591301, 0.8917460350261227]
      id: side_back
    - primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      id: side_cap
      primitive_poses:
        - position: [0.4701558627321117, 0.512653606874235, 0.3940786004940603]
          orientation: [-0.1732810800368124, 0.3414593513426788, 0.4180462609765395, 0.8237818293489169]
    - primitives:
        - dimensions: [0.04, 0.7, 0.6]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.4525361963591301, 0.8917460350261227]
          position: [0.2044659708457819, 0.1494609839460837, -0.2559213995059398]
      id: side_front
    - primitive_poses:
        - orientation: [0, 0, 0.4525361963591301, 0.8917460350261227]
          position: [0.6935968157014896, 0.2252964414230561, -0.1559213995059397]
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      id: side_left
    - primitive_poses:
        - orientation: [0, 0, 0.4525361963591301, 0.8917460350261227]
          position: [0.1286305133688095, 0.6385918288017912, -0.1559213995059397]
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      id: side_right
robot_model_name: panda
name: ""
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
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world