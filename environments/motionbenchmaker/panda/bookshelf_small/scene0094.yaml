robot_model_name: panda
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.1132258147870162, 0.993569280355334]
          position: [1.072688274332015, 0.3561967315872618, 0.09141916909529241]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
    - id: Can2
      primitive_poses:
        - orientation: [0, 0, 0.1132258147870162, 0.993569280355334]
          position: [0.8933451976299109, 0.24394860442284, 0.09141916909529241]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can3
      primitive_poses:
        - position: [0.7691765635442691, -0.1072366950721029, 0.09141916909529241]
          orientation: [0, 0, 0.1132258147870162, 0.993569280355334]
    - primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.1132258147870162, 0.993569280355334]
          position: [1.181094580062926, 0.3311884424037003, 0.01141916909529234]
      id: shelf_bottom
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.181094580062926, 0.3311884424037003, 0.3114191690952924]
          orientation: [0, 0, 0.1132258147870162, 0.993569280355334]
      id: shelf_top
    - primitive_poses:
        - orientation: [0, 0, 0.1132258147870162, 0.993569280355334]
          position: [1.293592271378508, -0.155991472462116, 0.1614191690952922]
      id: side_left
      primitives:
        - type: box
          dimensions: [1.2, 0.04, 0.34]
    - primitive_poses:
        - position: [1.068596888747344, 0.8183683572695166, 0.1614191690952922]
          orientation: [0, 0, 0.1132258147870162, 0.993569280355334]
      id: side_right
      primitives:
        - type: box
          dimensions: [1.2, 0.04, 0.34]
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
robot_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
name: ""