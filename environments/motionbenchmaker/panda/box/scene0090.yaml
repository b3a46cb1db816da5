world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, -0.2109563619772539, 0.977495479959535]
          position: [0.4941645859021749, -0.2088164698907151, -0.4311727537365178]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: base
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      primitive_poses:
        - position: [0.5102135110042009, -0.173365797224789, -0.5411727537365179]
          orientation: [0, 0, -0.210956361977254, 0.977495479959535]
    - id: side_back
      primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.210956361977254, 0.977495479959535]
          position: [0.829061700343126, -0.3177120204358203, -0.1811727537365178]
    - id: side_cap
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      primitive_poses:
        - position: [0.6013129936724652, -0.2146075752850836, 0.3688272462634822]
          orientation: [0.08077750804942392, 0.3742937556404227, -0.1948783745108817, 0.902995901336163]
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.6]
      id: side_front
      primitive_poses:
        - orientation: [0, 0, -0.210956361977254, 0.977495479959535]
          position: [0.1913653216652756, -0.02901957401375772, -0.2811727537365179]
    - id: side_left
      primitive_poses:
        - orientation: [0, 0, -0.210956361977254, 0.977495479959535]
          position: [0.3658672877931696, -0.4922139865637142, -0.1811727537365178]
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
    - primitive_poses:
        - orientation: [0, 0, -0.210956361977254, 0.977495479959535]
          position: [0.6545597342152322, 0.1454823921141362, -0.1811727537365178]
      id: side_right
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
name: ""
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
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world