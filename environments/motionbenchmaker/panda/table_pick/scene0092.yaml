world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, -0.594870067424538, 0.8038218726075608]
          position: [0.3387493781435854, -0.7879521073238052, 0.3287047109014497]
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.6564540351224817, -0.5801375577235579, 0.3787047109014496]
          orientation: [0, 0, -0.3861529033937823, 0.9224347864215401]
      id: Cube
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      id: Object1
      primitive_poses:
        - position: [0.3733337404181094, -1.314141702909208, 0.3787047109014496]
          orientation: [-0, -0, -0.9871063232173217, 0.1600659447364755]
    - primitive_poses:
        - orientation: [0, 0, 0.1132420958841639, 0.99356742484834]
          position: [0.2019077996461203, -1.128311637603594, 0.4287047109014497]
      id: Object2
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
    - primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      id: Object3
      primitive_poses:
        - position: [0.447685984416781, -0.6252663370579756, 0.4287047109014497]
          orientation: [-0, -0, -0.9473261073584827, 0.3202705829716875]
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object4
      primitive_poses:
        - position: [-0.04152397244855532, -0.6351577726127766, 0.4287047109014497]
          orientation: [-0, -0, -0.9707393567874671, 0.2401355891654847]
    - primitive_poses:
        - position: [0.652307951838039, -0.9280538603176003, 0.4287047109014497]
          orientation: [0, 0, -0.4910128104273726, 0.8711523517710396]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object5
    - id: table_leg_left_back
      primitive_poses:
        - orientation: [0, 0, -0.594870067424538, 0.8038218726075608]
          position: [1.320860328877248, -1.202385246927561, -0.1212952890985503]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.594870067424538, 0.8038218726075608]
          position: [1.057827043689062, -0.34168001812788, -0.1212952890985503]
      id: table_leg_left_front
    - id: table_leg_right_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [-0.3049162144110374, -1.699225896727468, -0.1212952890985503]
          orientation: [0, 0, -0.594870067424538, 0.8038218726075608]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_front
      primitive_poses:
        - orientation: [0, 0, -0.594870067424538, 0.8038218726075608]
          position: [-0.5679494995992234, -0.8385206679277868, -0.1212952890985503]
    - id: table_top
      primitive_poses:
        - orientation: [0, 0, -0.594870067424538, 0.8038218726075608]
          position: [0.3764554146390124, -1.020452957427674, 0.2287047109014496]
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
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
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    twist: []