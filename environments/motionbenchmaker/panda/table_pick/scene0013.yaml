robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
    twist: []
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
name: ""
robot_model_name: panda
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
world:
  collision_objects:
    - primitive_poses:
        - position: [0.700132463019663, 0.5891222234231432, 0.2449151425721275]
          orientation: [0, 0, 0.2872602918522273, 0.957852558969789]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      id: Can1
    - id: Cube
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      primitive_poses:
        - position: [0.2590042518159972, 0.8230341111497028, 0.2949151425721275]
          orientation: [0, 0, 0.820056241583051, 0.5722829375760569]
    - id: Object1
      primitive_poses:
        - position: [1.216088016045098, 0.8132593275755559, 0.2949151425721275]
          orientation: [0, 0, 0.3293458739808361, 0.9442093492927293]
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
    - primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      id: Object2
      primitive_poses:
        - orientation: [0, 0, -0.1562294589348219, 0.987720788563718]
          position: [0.9423113678202327, 0.4650325859655922, 0.3449151425721275]
    - id: Object3
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.4171053826820495, 0.9088581295987076]
          position: [0.4505803865032553, 0.6786537232171383, 0.3449151425721275]
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.2088340471892855, 0.9779510932222241]
          position: [0.6016785185915323, 0.1262966141656617, 0.3449151425721275]
      id: Object4
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.3549949425394227, 0.9348682210725917]
          position: [0.7043288123693087, 0.8159492726076986, 0.3449151425721275]
      id: Object5
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_back
      primitive_poses:
        - position: [0.7586817298438118, 1.605922255486984, -0.2050848574278725]
          orientation: [0, 0, 0.2872602918522273, 0.957852558969789]
    - primitive_poses:
        - position: [0.007214985338859843, 1.110646845333068, -0.2050848574278725]
          orientation: [0, 0, 0.2872602918522273, 0.957852558969789]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_front
    - primitive_poses:
        - position: [1.694201949023431, 0.1864850714220749, -0.2050848574278725]
          orientation: [0, 0, 0.2872602918522273, 0.957852558969789]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_back
    - primitive_poses:
        - position: [0.9427352045184789, -0.3087903387318411, -0.2050848574278725]
          orientation: [0, 0, 0.2872602918522273, 0.957852558969789]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_front
    - primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - position: [0.8507084671811453, 0.6485659583775714, 0.1449151425721275]
          orientation: [0, 0, 0.2872602918522273, 0.957852558969789]
      id: table_top