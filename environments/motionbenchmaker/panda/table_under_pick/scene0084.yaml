world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, -0.163019487429467, 0.9866228492784027]
          position: [0.8724651054893436, -0.1797012867435268, 0.3967563286068512]
      id: Can1
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, -0.6145028404482342, 0.7889146082314941]
          position: [0.9683990780305539, 0.2130815309109098, 0.4467563286068511]
      id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
    - primitive_poses:
        - position: [1.373660302154552, -0.3833584678944915, 0.4467563286068511]
          orientation: [0, 0, 0.4992023758499466, 0.866485422812045]
      id: Object1
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
    - id: Object2
      primitive_poses:
        - position: [1.013874022510271, -0.3622412583561312, 0.4967563286068511]
          orientation: [0, 0, -0.552284115416579, 0.8336559577298819]
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
    - primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      primitive_poses:
        - position: [0.6476272124213132, 0.08685681416969415, 0.4967563286068511]
          orientation: [0, 0, -0.584268446909721, 0.8115604610537052]
      id: Object3
    - id: Object4
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.1896256057341364, 0.9818564710027438]
          position: [0.6090921829486404, -0.22560876084682, 0.4967563286068511]
    - primitive_poses:
        - orientation: [0, 0, 0.1594058802029183, 0.987213130664667]
          position: [1.119558844772551, 0.06273040613854652, 0.4967563286068511]
      id: Object5
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - primitive_poses:
        - position: [1.765263387638888, 0.4548189191243286, -0.05324367139314887]
          orientation: [0, 0, -0.163019487429467, 0.9866228492784027]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_back
    - primitive_poses:
        - orientation: [0, 0, -0.163019487429467, 0.9866228492784027]
          position: [0.9130990235460668, 0.7443286712403465, -0.05324367139314887]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_front
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_back
      primitive_poses:
        - position: [1.218411633641965, -1.154824879717666, -0.05324367139314887]
          orientation: [0, 0, -0.163019487429467, 0.9866228492784027]
    - primitive_poses:
        - position: [0.366247269549144, -0.8653151276016484, -0.05324367139314887]
          orientation: [0, 0, -0.163019487429467, 0.9866228492784027]
      id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_top
      primitive_poses:
        - orientation: [0, 0, -0.163019487429467, 0.9866228492784027]
          position: [1.065755328594016, -0.2052481042386599, 0.2967563286068511]
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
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
robot_model_name: panda
name: ""
robot_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    joint_names: [virtual_joint]
    wrench: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]