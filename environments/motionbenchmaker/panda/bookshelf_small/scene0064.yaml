robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_model_name: panda
name: ""
world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.6663815255366058, -0.8810307935270827, 0.1519119822319306]
          orientation: [0, 0, -0.3867643999667304, 0.9221785612983935]
      id: Can1
    - id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7158213902996932, -0.5520831522474573, 0.1519119822319306]
          orientation: [0, 0, -0.3867643999667304, 0.9221785612983935]
    - primitive_poses:
        - position: [0.6518253114721393, -0.3345828630355785, 0.1519119822319306]
          orientation: [0, 0, -0.3867643999667304, 0.9221785612983935]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can3
    - id: shelf_bottom
      primitive_poses:
        - orientation: [0, 0, -0.3867643999667305, 0.9221785612983935]
          position: [0.7836115179954344, -0.9060431458798686, 0.07191198223193057]
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      id: shelf_top
      primitive_poses:
        - position: [0.7836115179954344, -0.9060431458798686, 0.3719119822319306]
          orientation: [0, 0, -0.3867643999667305, 0.9221785612983935]
    - primitive_poses:
        - orientation: [0, 0, -0.3867643999667305, 0.9221785612983935]
          position: [0.4269456800726785, -1.256456444798244, 0.2219119822319305]
      id: side_left
      primitives:
        - type: box
          dimensions: [1.2, 0.04, 0.34]
    - primitives:
        - type: box
          dimensions: [1.2, 0.04, 0.34]
      primitive_poses:
        - orientation: [0, 0, -0.3867643999667305, 0.9221785612983935]
          position: [1.14027735591819, -0.5556298469614936, 0.2219119822319305]
      id: side_right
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