name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - position: [0.3752667054480302, 0.851866302072025, 0.2669537065221477]
          orientation: [0, 0, 0.4694648356264489, 0.8829511697201784]
    - primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      id: Cube
      primitive_poses:
        - orientation: [0, 0, 0.666037998244995, 0.7459178137662351]
          position: [-0.04399966091509083, 0.8515667875605186, 0.3169537065221476]
    - primitive_poses:
        - orientation: [0, 0, 0.9506472231418439, 0.3102738421664017]
          position: [0.5231985211555938, 1.19868927018279, 0.3169537065221476]
      id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      id: Object2
      primitive_poses:
        - position: [0.6597350069744019, 0.9482272716267628, 0.3669537065221476]
          orientation: [0, 0, 0.01091264294186243, 0.9999404553392284]
    - primitive_poses:
        - position: [0.09644912947412221, 0.8059437480811029, 0.3669537065221476]
          orientation: [0, 0, 0.1455146611709843, 0.9893560953389299]
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      id: Object3
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, 0.9318355661791705, 0.3628808035754231]
          position: [0.5391857754837719, 0.5447405872697886, 0.3669537065221476]
      id: Object4
    - id: Object5
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.8503428095397717, 0.5262291385546866]
          position: [0.3457262392434035, 1.021114248366258, 0.3669537065221476]
    - primitive_poses:
        - orientation: [0, 0, 0.4694648356264489, 0.8829511697201784]
          position: [0.02295528265257543, 1.823986636510686, -0.1830462934778524]
      id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_front
      primitive_poses:
        - position: [-0.480329699945841, 1.07786049014473, -0.1830462934778524]
          orientation: [0, 0, 0.4694648356264489, 0.8829511697201784]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_back
      primitive_poses:
        - position: [1.432304670232714, 0.8733372249358992, -0.1830462934778524]
          orientation: [0, 0, 0.4694648356264489, 0.8829511697201784]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.9290196876342978, 0.1272110785699433, -0.1830462934778524]
          orientation: [0, 0, 0.4694648356264489, 0.8829511697201784]
      id: table_leg_right_front
    - id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.4694648356264489, 0.8829511697201784]
          position: [0.4759874851434366, 0.9755988575403145, 0.1669537065221476]
robot_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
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