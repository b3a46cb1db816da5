robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
      primitive_poses:
        - orientation: [0, 0, -0.6111964147498629, 0.7914789590361285]
          position: [0.1528524844615009, -0.9976343580410949, 0.03151570251164126]
    - id: Can2
      primitive_poses:
        - position: [0.3809143067833222, -0.7313064308193401, 0.03151570251164126]
          orientation: [0, 0, -0.6111964147498629, 0.7914789590361285]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can3
      primitive_poses:
        - position: [0.3632650831901293, -0.5292007309757558, 0.03151570251164126]
          orientation: [0, 0, -0.6111964147498629, 0.7914789590361285]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: shelf_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.6111964147498629, 0.7914789590361285]
          position: [0.2985172946534491, -1.062920878032161, -0.04848429748835881]
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.2985172946534491, -1.062920878032161, 0.2515157025116412]
          orientation: [0, 0, -0.6111964147498629, 0.7914789590361285]
      id: shelf_top
    - primitive_poses:
        - position: [-0.1852318074593862, -1.189359820629075, 0.1015157025116411]
          orientation: [0, 0, -0.6111964147498629, 0.7914789590361285]
      id: side_left
      primitives:
        - type: box
          dimensions: [1.2, 0.04, 0.34]
    - id: side_right
      primitives:
        - dimensions: [1.2, 0.04, 0.34]
          type: box
      primitive_poses:
        - position: [0.7822663967662844, -0.9364819354352473, 0.1015157025116411]
          orientation: [0, 0, -0.6111964147498629, 0.7914789590361285]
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
name: ""