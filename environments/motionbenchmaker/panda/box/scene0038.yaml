robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    twist: []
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
robot_model_name: panda
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [0.0233290976720564, -0.6394950106666789, -0.3879274347369256]
          orientation: [0, 0, -0.6347186006919007, 0.7727433583899092]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      primitive_poses:
        - position: [0.162792947401185, -0.6118759562466298, -0.4979274347369257]
          orientation: [0, 0, -0.6347186006919007, 0.7727433583899092]
      id: base
    - id: side_back
      primitive_poses:
        - position: [0.2307855559561858, -0.9552081644384718, -0.1379274347369256]
          orientation: [0, 0, -0.6347186006919007, 0.7727433583899092]
      primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
    - id: side_cap
      primitive_poses:
        - orientation: [0.2430407236641544, 0.2958919193876226, -0.5863436779782731, 0.7138489125696166]
          position: [0.1822194069883281, -0.7099708728728704, 0.4120725652630745]
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
    - id: side_front
      primitive_poses:
        - position: [0.09480033884618408, -0.2685437480547876, -0.2379274347369257]
          orientation: [0, 0, -0.6347186006919007, 0.7727433583899092]
      primitives:
        - dimensions: [0.04, 0.7, 0.6]
          type: box
    - primitive_poses:
        - orientation: [0, 0, -0.6347186006919007, 0.7727433583899092]
          position: [-0.1805392607906571, -0.6798685648016307, -0.1379274347369256]
      id: side_left
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
    - primitive_poses:
        - orientation: [0, 0, -0.6347186006919007, 0.7727433583899092]
          position: [0.5061251555930271, -0.5438833476916289, -0.1379274347369256]
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      id: side_right