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
robot_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
robot_model_name: panda
world:
  collision_objects:
    - id: Can1
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.6411398589424216, 0.7674240557053784]
          position: [0.1195661400638046, 0.9131267994831859, 0.204592804648571]
    - primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      id: Cube
      primitive_poses:
        - orientation: [0, 0, 0.8578334730793543, 0.5139277502379228]
          position: [-0.3634007404935352, 0.8023527511326332, 0.2545928046485709]
    - id: Object1
      primitive_poses:
        - position: [0.1033834635872446, 1.393099788417955, 0.2545928046485709]
          orientation: [0, 0, 0.6162245289458889, 0.7875705237789294]
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.630914963373168, 0.7758519891009071]
          position: [0.3877103404056823, 0.9824326229318975, 0.304592804648571]
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      id: Object2
    - primitive_poses:
        - position: [-0.1939706993109865, 0.8396385686781775, 0.304592804648571]
          orientation: [0, 0, -0.03974208954074279, 0.9992099710866258]
      id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
    - id: Object4
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.8351809690312767, 0.5499752257765596]
          position: [0.3484316156393561, 0.7473888816995208, 0.304592804648571]
    - primitive_poses:
        - position: [-0.05616765931656564, 1.144209550409422, 0.304592804648571]
          orientation: [0, 0, 0.9912654785901894, 0.1318815792874907]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object5
    - primitive_poses:
        - position: [-0.602835341278624, 1.704538577931204, -0.2454071953514291]
          orientation: [0, 0, 0.6411398589424216, 0.7674240557053784]
      id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - id: table_leg_left_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.6411398589424216, 0.7674240557053784]
          position: [-0.7629267675741493, 0.818891506448063, -0.2454071953514291]
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.070053571522865, 1.402143661595212, -0.2454071953514291]
          orientation: [0, 0, 0.6411398589424216, 0.7674240557053784]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_front
      primitive_poses:
        - position: [0.9099621452273399, 0.5164965901120707, -0.2454071953514291]
          orientation: [0, 0, 0.6411398589424216, 0.7674240557053784]
    - primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      id: table_top
      primitive_poses:
        - orientation: [0, 0, 0.6411398589424216, 0.7674240557053784]
          position: [0.1535634019743579, 1.110517584021637, 0.1045928046485709]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]