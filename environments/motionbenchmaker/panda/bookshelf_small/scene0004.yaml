fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
name: ""
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, -0.6955877732127604, 0.7184411247673069]
          position: [-0.4512002569173538, -1.206535299144475, 0.004938109424608539]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
    - primitive_poses:
        - position: [0.38048872504908, -0.9795404667100316, 0.004938109424608539]
          orientation: [0, 0, -0.6955877732127604, 0.7184411247673069]
      id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.04703862508401645, -0.790217127588154, 0.004938109424608539]
          orientation: [0, 0, -0.6955877732127604, 0.7184411247673069]
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [-0.04384894918515907, -1.293416995824736, -0.07506189057539153]
          orientation: [0, 0, -0.6955877732127606, 0.7184411247673069]
      id: shelf_bottom
    - id: shelf_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - position: [-0.04384894918515907, -1.293416995824736, 0.2249381094246085]
          orientation: [0, 0, -0.6955877732127606, 0.7184411247673069]
    - primitives:
        - dimensions: [1.2, 0.04, 0.34]
          type: box
      id: side_left
      primitive_poses:
        - position: [-0.5435878113465211, -1.309574645581649, 0.07493810942460838]
          orientation: [0, 0, -0.6955877732127606, 0.7184411247673069]
    - id: side_right
      primitive_poses:
        - position: [0.4558899129762031, -1.277259346067823, 0.07493810942460838]
          orientation: [0, 0, -0.6955877732127606, 0.7184411247673069]
      primitives:
        - dimensions: [1.2, 0.04, 0.34]
          type: box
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
robot_state:
  multi_dof_joint_state:
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
robot_model_name: panda