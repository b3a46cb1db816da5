robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    twist: []
    wrench: []
robot_model_name: panda
world:
  collision_objects:
    - id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.08720893063919138, 1.06949024920213, 0.0636028510588863]
          orientation: [0, 0, 0.6120770461299473, 0.7907981345456238]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can2
      primitive_poses:
        - orientation: [0, 0, 0.6120770461299473, 0.7907981345456238]
          position: [0.33511980424623, 0.7535097568845525, 0.0636028510588863]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.1622944480595216, 0.6757390471578256, 0.0636028510588863]
          orientation: [0, 0, 0.6120770461299473, 0.7907981345456238]
      id: Can3
    - primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.2783528784080628, 1.07811070507235, -0.01639714894111377]
          orientation: [0, 0, 0.6120770461299473, 0.7907981345456238]
      id: shelf_bottom
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.6120770461299473, 0.7907981345456238]
          position: [0.2783528784080628, 1.07811070507235, 0.2836028510588863]
      id: shelf_top
    - id: side_left
      primitive_poses:
        - position: [0.7623822646858207, 0.952749015471512, 0.1336028510588861]
          orientation: [0, 0, 0.6120770461299473, 0.7907981345456238]
      primitives:
        - type: box
          dimensions: [1.2, 0.04, 0.34]
    - id: side_right
      primitive_poses:
        - position: [-0.2056765078696952, 1.203472394673189, 0.1336028510588861]
          orientation: [0, 0, 0.6120770461299473, 0.7907981345456238]
      primitives:
        - dimensions: [1.2, 0.04, 0.34]
          type: box
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
name: ""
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