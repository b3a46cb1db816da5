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
robot_state:
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
robot_model_name: panda
name: ""
world:
  collision_objects:
    - primitive_poses:
        - position: [0.9057393785578287, 0.7297421334690922, 0.2230697299578516]
          orientation: [0, 0, 0.3897093562007148, 0.9209379011038824]
      id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.3897093562007148, 0.9209379011038824]
          position: [0.8990325081471537, 0.4576171058144666, 0.2230697299578516]
    - id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.3897093562007148, 0.9209379011038824]
          position: [0.7216837125838241, 0.3510125796663283, 0.2230697299578516]
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      id: shelf_bottom
      primitive_poses:
        - orientation: [0, 0, 0.3897093562007148, 0.9209379011038824]
          position: [0.9158192198343615, 0.8592801187830017, 0.1430697299578516]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.9158192198343615, 0.8592801187830017, 0.4430697299578516]
          orientation: [0, 0, 0.3897093562007148, 0.9209379011038824]
    - primitive_poses:
        - position: [1.274717336374393, 0.5111535010933773, 0.2930697299578515]
          orientation: [0, 0, 0.3897093562007148, 0.9209379011038824]
      primitives:
        - dimensions: [1.2, 0.04, 0.34]
          type: box
      id: side_left
    - primitive_poses:
        - position: [0.5569211032943299, 1.207406736472626, 0.2930697299578515]
          orientation: [0, 0, 0.3897093562007148, 0.9209379011038824]
      id: side_right
      primitives:
        - dimensions: [1.2, 0.04, 0.34]
          type: box