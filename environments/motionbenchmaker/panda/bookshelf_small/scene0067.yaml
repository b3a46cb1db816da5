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
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - position: [0.2896933572827851, -1.023823488347537, 0.4873350845910009]
          orientation: [0, 0, -0.5312887441157063, 0.8471908110785643]
    - primitive_poses:
        - position: [0.4548748577598751, -0.721747384366855, 0.4873350845910009]
          orientation: [0, 0, -0.5312887441157063, 0.8471908110785643]
      id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, -0.5312887441157063, 0.8471908110785643]
          position: [0.2815250615553598, -0.5834320136198345, 0.4873350845910009]
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.4378830983571724, -1.063224055579784, 0.4073350845910009]
          orientation: [0, 0, -0.5312887441157063, 0.8471908110785643]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.4378830983571724, -1.063224055579784, 0.7073350845910009]
          orientation: [0, 0, -0.5312887441157063, 0.8471908110785643]
    - primitives:
        - type: box
          dimensions: [1.2, 0.04, 0.34]
      id: side_left
      primitive_poses:
        - position: [-0.0122198436871245, -1.28095632595574, 0.5573350845910008]
          orientation: [0, 0, -0.5312887441157063, 0.8471908110785643]
    - primitive_poses:
        - position: [0.8879860404014693, -0.8454917852038284, 0.5573350845910008]
          orientation: [0, 0, -0.5312887441157063, 0.8471908110785643]
      id: side_right
      primitives:
        - type: box
          dimensions: [1.2, 0.04, 0.34]
name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_model_name: panda