robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
robot_model_name: panda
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
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
name: ""
world:
  collision_objects:
    - primitive_poses:
        - position: [0.9109863375457934, 0.6367410306974871, 0.5163727164467294]
          orientation: [0, 0, 0.2401546081613228, 0.9707346517864094]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
    - id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7675899073502334, 0.479864484564315, 0.5163727164467294]
          orientation: [0, 0, 0.2401546081613228, 0.9707346517864094]
    - primitive_poses:
        - orientation: [0, 0, 0.2401546081613228, 0.9707346517864094]
          position: [0.7506060373500509, 0.08313722951354907, 0.5163727164467294]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can3
    - primitive_poses:
        - orientation: [0, 0, 0.2401546081613228, 0.9707346517864094]
          position: [1.057378759439258, 0.5734571645692577, 0.4363727164467294]
      id: shelf_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - id: shelf_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - position: [1.057378759439258, 0.5734571645692577, 0.7363727164467294]
          orientation: [0, 0, 0.2401546081613228, 0.9707346517864094]
    - id: side_left
      primitives:
        - dimensions: [1.2, 0.04, 0.34]
          type: box
      primitive_poses:
        - position: [1.290505159367641, 0.1311314003903761, 0.5863727164467293]
          orientation: [0, 0, 0.2401546081613228, 0.9707346517864094]
    - primitive_poses:
        - position: [0.8242523595108744, 1.015782928748139, 0.5863727164467293]
          orientation: [0, 0, 0.2401546081613228, 0.9707346517864094]
      id: side_right
      primitives:
        - type: box
          dimensions: [1.2, 0.04, 0.34]