robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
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
world:
  collision_objects:
    - primitive_poses:
        - position: [0.5405335197743455, -0.2905781269368847, -0.4084650306958161]
          orientation: [0, 0, -0.2704439665845587, 0.9627357170781657]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
    - id: base
      primitive_poses:
        - orientation: [0, 0, -0.2704439665845587, 0.9627357170781657]
          position: [0.5391348402024927, -0.2928712078141993, -0.5184650306958162]
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
    - id: side_back
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.2704439665845587, 0.9627357170781657]
          position: [0.8379368828590996, -0.4751274540836732, -0.1584650306958161]
    - id: side_cap
      primitive_poses:
        - position: [0.6245068523900946, -0.344944421034049, 0.391534969304184]
          orientation: [0.1035559652382411, 0.3686420803186519, -0.2498321459011352, 0.8893610501682355]
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
    - primitive_poses:
        - orientation: [0, 0, -0.2704439665845587, 0.9627357170781657]
          position: [0.2403327975458856, -0.1106149615447252, -0.2584650306958162]
      primitives:
        - dimensions: [0.04, 0.7, 0.6]
          type: box
      id: side_front
    - primitive_poses:
        - position: [0.3568785939330187, -0.5916732504708063, -0.1584650306958161]
          orientation: [0, 0, -0.2704439665845587, 0.9627357170781657]
      id: side_left
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
    - primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      id: side_right
      primitive_poses:
        - orientation: [0, 0, -0.2704439665845587, 0.9627357170781657]
          position: [0.7213910864719667, 0.005930834842407778, -0.1584650306958161]