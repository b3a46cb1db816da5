fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
world:
  collision_objects:
    - id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.00744687820370808, 0.999972271618078]
          position: [0.5615914659381354, 0.002385271930813216, -0.4212208127539968]
    - primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      id: base
      primitive_poses:
        - position: [0.5613501185475335, -0.01381798178819124, -0.5312208127539969]
          orientation: [0, 0, -0.00744687820370808, 0.999972271618078]
    - id: side_back
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.00744687820370808, 0.999972271618078]
          position: [0.9113112993510467, -0.01903065198786883, -0.1712208127539968]
    - id: side_cap
      primitive_poses:
        - position: [0.6613390273485372, -0.01530731613095627, 0.3787791872460032]
          orientation: [0.002851491457308925, 0.3829003660412928, -0.006879316205100382, 0.9237596298228578]
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
    - primitives:
        - dimensions: [0.04, 0.7, 0.6]
          type: box
      id: side_front
      primitive_poses:
        - position: [0.2113889377440201, -0.008605311588513661, -0.2712208127539969]
          orientation: [0, 0, -0.00744687820370808, 0.999972271618078]
    - primitive_poses:
        - position: [0.5561374483478558, -0.3637791625917047, -0.1712208127539968]
          orientation: [0, 0, -0.00744687820370808, 0.999972271618078]
      id: side_left
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
    - primitive_poses:
        - position: [0.5665627887472111, 0.3361431990153221, -0.1712208127539968]
          orientation: [0, 0, -0.00744687820370808, 0.999972271618078]
      id: side_right
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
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
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    twist: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
robot_model_name: panda
name: ""