robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
robot_model_name: panda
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
name: ""
world:
  collision_objects:
    - primitive_poses:
        - position: [0.5720638683622035, 0.03398509449517885, -0.4121971524239993]
          orientation: [0, 0, 0.09973453901838913, 0.9950140811701056]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: base
      primitive_poses:
        - position: [0.551428927996334, 0.1358844596014728, -0.5221971524239994]
          orientation: [0, 0, 0.09973453901838913, 0.9950140811701056]
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.09973453901838913, 0.9950140811701056]
          position: [0.8944660432050865, 0.2053505490930874, -0.1621971524239993]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      id: side_back
    - id: side_cap
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      primitive_poses:
        - position: [0.6494395323416919, 0.1557319137419341, 0.3878028475760007]
          orientation: [-0.03818945042876769, 0.3810018204602648, 0.0921332955513873, 0.9191793266456516]
    - primitive_poses:
        - orientation: [0, 0, 0.09973453901838913, 0.9950140811701056]
          position: [0.2083918127875815, 0.06641837010985827, -0.2621971524239994]
      id: side_front
      primitives:
        - dimensions: [0.04, 0.7, 0.6]
          type: box
    - primitive_poses:
        - position: [0.6208950174879486, -0.2071526556072797, -0.1621971524239993]
          orientation: [0, 0, 0.09973453901838913, 0.9950140811701056]
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      id: side_left
    - id: side_right
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.09973453901838913, 0.9950140811701056]
          position: [0.4819628385047194, 0.4789215748102254, -0.1621971524239993]