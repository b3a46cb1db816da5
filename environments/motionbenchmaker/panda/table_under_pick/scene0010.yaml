robot_model_name: panda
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
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - position: [0.7478176308505406, 0.523732632882844, 0.3773446079826963]
          orientation: [0, 0, 0.2667794621009451, 0.9637576036541192]
      id: Can1
    - id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      primitive_poses:
        - orientation: [0, 0, -0.03821226241994779, 0.9992696447910089]
          position: [0.4085778178863112, 0.8540705402967782, 0.4273446079826962]
    - primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      id: Object1
      primitive_poses:
        - position: [1.273670757447144, 0.7645680904785387, 0.4273446079826962]
          orientation: [0, 0, 0.4537913738661283, 0.8911079558643228]
    - primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - position: [1.05737031190876, 0.5792117910534824, 0.4773446079826963]
          orientation: [0, 0, -0.1978380866102037, 0.980234712447184]
      id: Object2
    - primitive_poses:
        - position: [0.4769079419523421, 0.6363040851611665, 0.4773446079826963]
          orientation: [0, 0, -0.3602869721475213, 0.9328415179979777]
      id: Object3
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
    - id: Object4
      primitive_poses:
        - position: [0.7516828213580594, 0.2551754974528166, 0.4773446079826963]
          orientation: [0, 0, 0.1745593652638342, 0.984646651341834]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - id: Object5
      primitive_poses:
        - orientation: [0, 0, 0.01395667405849565, 0.9999026008813182]
          position: [0.8719777907953171, 0.7755521569343165, 0.4773446079826963]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.2667794621009451, 0.9637576036541192]
          position: [0.8964600365479296, 1.605316004993665, -0.07265539201730378]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_front
      primitive_poses:
        - orientation: [0, 0, 0.2667794621009451, 0.9637576036541192]
          position: [0.1245683430658947, 1.14251668181629, -0.07265539201730378]
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.2667794621009451, 0.9637576036541192]
          position: [1.770636535882971, 0.1472983617498221, -0.07265539201730378]
    - id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.2667794621009451, 0.9637576036541192]
          position: [0.9987448424009365, -0.3155009614275531, -0.07265539201730378]
    - id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - position: [0.9476024394744331, 0.6449075217830563, 0.2773446079826962]
          orientation: [0, 0, 0.2667794621009451, 0.9637576036541192]