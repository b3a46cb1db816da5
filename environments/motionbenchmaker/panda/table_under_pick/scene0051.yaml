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
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - position: [0.6598518007115421, 0.6496668756273353, 0.3379536261853928]
          orientation: [0, 0, 0.3184461756802429, 0.9479409439382961]
    - id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      primitive_poses:
        - position: [0.3302358474484214, 0.8958530307509592, 0.3879536261853928]
          orientation: [0, 0, 0.5893893746851354, 0.8078490979188285]
    - primitive_poses:
        - position: [1.035376724851644, 0.9840540324797773, 0.3879536261853928]
          orientation: [0, 0, -0.2915276143211215, 0.9565624130647384]
      id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - orientation: [0, 0, 0.8897779208922953, 0.4563937461146726]
          position: [1.042213403466525, 0.6112059031859678, 0.4379536261853928]
    - primitive_poses:
        - orientation: [0, 0, 0.6659013726086931, 0.7460397857740956]
          position: [0.3356898014692768, 0.6637698940068781, 0.4379536261853928]
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      id: Object3
    - id: Object4
      primitive_poses:
        - orientation: [0, 0, 0.8774611604499784, 0.4796476956077006]
          position: [0.5920291024412807, 0.2769832300103998, 0.4379536261853928]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - primitive_poses:
        - position: [0.6169853656800657, 0.9935865476396603, 0.4379536261853928]
          orientation: [0, 0, 0.8497554780513972, 0.5271770362237351]
      id: Object5
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_back
      primitive_poses:
        - orientation: [0, 0, 0.3184461756802429, 0.9479409439382961]
          position: [0.6582569690884398, 1.718563859535614, -0.1120463738146072]
    - id: table_leg_left_front
      primitive_poses:
        - orientation: [0, 0, 0.3184461756802429, 0.9479409439382961]
          position: [-0.05920869066189063, 1.175201156473448, -0.1120463738146072]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_back
      primitive_poses:
        - position: [1.684608741539197, 0.3633509466738793, -0.1120463738146072]
          orientation: [0, 0, 0.3184461756802429, 0.9479409439382961]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.3184461756802429, 0.9479409439382961]
          position: [0.9671430817888672, -0.1800117563882866, -0.1120463738146072]
      id: table_leg_right_front
    - id: table_top
      primitive_poses:
        - orientation: [0, 0, 0.3184461756802429, 0.9479409439382961]
          position: [0.8127000254386536, 0.769276051573664, 0.2379536261853927]
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
name: ""
robot_model_name: panda