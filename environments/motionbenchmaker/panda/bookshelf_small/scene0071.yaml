robot_model_name: panda
name: ""
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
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
world:
  collision_objects:
    - primitive_poses:
        - position: [0.9833269352691846, -0.3546917769119065, 0.5605794764746976]
          orientation: [0, 0, -0.2415878292127349, 0.9703789573029077]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
    - primitive_poses:
        - position: [0.7412849338649969, -0.3841003235560188, 0.5605794764746976]
          orientation: [0, 0, -0.2415878292127349, 0.9703789573029077]
      id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.3629439542148604, -0.6702763262096636, 0.5605794764746976]
          orientation: [0, 0, -0.2415878292127349, 0.9703789573029077]
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: shelf_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.2415878292127349, 0.9703789573029077]
          position: [0.9671414707190603, -0.5984645331630294, 0.4805794764746976]
    - primitive_poses:
        - position: [0.9671414707190603, -0.5984645331630294, 0.7805794764746976]
          orientation: [0, 0, -0.2415878292127349, 0.9703789573029077]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.2, 0.04, 0.34]
      primitive_poses:
        - orientation: [0, 0, -0.2415878292127349, 0.9703789573029077]
          position: [0.7327097249105337, -1.040099853939308, 0.6305794764746975]
    - primitive_poses:
        - position: [1.201573216527587, -0.1568292123867509, 0.6305794764746975]
          orientation: [0, 0, -0.2415878292127349, 0.9703789573029077]
      id: side_right
      primitives:
        - type: box
          dimensions: [1.2, 0.04, 0.34]