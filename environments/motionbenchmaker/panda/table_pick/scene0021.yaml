robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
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
        - orientation: [0, 0, -0.6263742690578378, 0.7795224660407547]
          position: [0.2249022656963407, -0.8864140697851729, 0.3368958697899547]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
    - primitive_poses:
        - orientation: [0, 0, -0.2842464356104039, 0.958751252329185]
          position: [0.5660372773168949, -0.5649629328140588, 0.3868958697899547]
      id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
    - id: Object1
      primitive_poses:
        - orientation: [-0, -0, -0.9370835147576765, 0.349105265456423]
          position: [0.2312688604273954, -1.363476957841107, 0.3868958697899547]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      id: Object2
      primitive_poses:
        - position: [0.003536548773700687, -1.128324241907549, 0.4368958697899547]
          orientation: [0, 0, -0.1172972579091843, 0.9930968499028613]
    - id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - orientation: [-0, -0, -0.9375396557807795, 0.3478784181843677]
          position: [0.3105699576342266, -0.5707850844786962, 0.4368958697899547]
    - id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, 0.08430828561304141, 0.996439718686981]
          position: [-0.0499540535140216, -0.7738460924377037, 0.4368958697899547]
    - id: Object5
      primitive_poses:
        - orientation: [0, 0, -0.8045487179884404, 0.5938866561753655]
          position: [0.406012069129898, -1.065776095622499, 0.4368958697899547]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - primitive_poses:
        - position: [1.183051154791479, -1.291443074930868, -0.1131041302100453]
          orientation: [0, 0, -0.6263742690578378, 0.7795224660407547]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_back
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_front
      primitive_poses:
        - orientation: [0, 0, -0.6263742690578378, 0.7795224660407547]
          position: [0.9892716596794114, -0.4125520081460748, -0.1131041302100453]
    - primitive_poses:
        - orientation: [0, 0, -0.6263742690578378, 0.7795224660407547]
          position: [-0.4770764158020201, -1.657471010142551, -0.1131041302100453]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_back
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_front
      primitive_poses:
        - orientation: [0, 0, -0.6263742690578378, 0.7795224660407547]
          position: [-0.6708559109140875, -0.7785799433577575, -0.1131041302100453]
    - id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - position: [0.2560976219386957, -1.035011509144313, 0.2368958697899546]
          orientation: [0, 0, -0.6263742690578378, 0.7795224660407547]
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