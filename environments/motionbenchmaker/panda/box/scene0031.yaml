robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_model_name: panda
world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.641135369719315, 0.7674278061778044]
          position: [0.2428862047934825, -0.5105798696809273, -0.4353059874857976]
    - primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      id: base
      primitive_poses:
        - position: [0.0583134472130187, -0.5439458592770963, -0.5453059874857977]
          orientation: [0, 0, -0.6411353697193147, 0.7674278061778044]
    - primitive_poses:
        - position: [0.1205752535994331, -0.8883634364497786, -0.1853059874857976]
          orientation: [0, 0, -0.6411353697193147, 0.7674278061778044]
      id: side_back
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
    - primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      primitive_poses:
        - orientation: [0.2454977750036115, 0.2938565360620098, -0.5922713945256841, 0.7089384838676163]
          position: [0.07610253475199424, -0.642350881326434, 0.3646940125142024]
      id: side_cap
    - id: side_front
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.6]
      primitive_poses:
        - position: [-0.003948359173395706, -0.1995282821044139, -0.2853059874857977]
          orientation: [0, 0, -0.6411353697193147, 0.7674278061778044]
    - id: side_left
      primitive_poses:
        - orientation: [0, 0, -0.6411353697193147, 0.7674278061778044]
          position: [-0.2861041299596638, -0.6062076656635107, -0.1853059874857976]
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
    - primitive_poses:
        - position: [0.4027310243857012, -0.4816840528906819, -0.1853059874857976]
          orientation: [0, 0, -0.6411353697193147, 0.7674278061778044]
      id: side_right
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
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
name: ""