world:
  collision_objects:
    - primitive_poses:
        - position: [0.1731299434239488, -0.5621627672304548, -0.4103932542253111]
          orientation: [0, 0, -0.5337139308433515, 0.845665087386099]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
    - id: base
      primitive_poses:
        - orientation: [0, 0, -0.5337139308433514, 0.8456650873860989]
          position: [0.2769772421241818, -0.5126601131882002, -0.5203932542253111]
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
    - primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
      primitive_poses:
        - position: [0.4275818501407987, -0.8286003797642748, -0.1603932542253111]
          orientation: [0, 0, -0.5337139308433514, 0.8456650873860989]
      id: side_back
    - primitive_poses:
        - position: [0.3200071301289296, -0.6029287607813644, 0.389606745774689]
          orientation: [0.2043649261899813, 0.3238144503592306, -0.4930370543069, 0.7812129298483786]
      id: side_cap
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.6]
      primitive_poses:
        - position: [0.126372634107565, -0.1967198466121255, -0.2603932542253112]
          orientation: [0, 0, -0.5337139308433514, 0.8456650873860989]
      id: side_front
    - id: side_left
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.5337139308433514, 0.8456650873860989]
          position: [-0.03896302445189292, -0.6632647212048171, -0.1603932542253111]
    - primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - position: [0.5929175087002566, -0.3620555051715832, -0.1603932542253111]
          orientation: [0, 0, -0.5337139308433514, 0.8456650873860989]
      id: side_right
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
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    joint_names: [virtual_joint]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
name: ""