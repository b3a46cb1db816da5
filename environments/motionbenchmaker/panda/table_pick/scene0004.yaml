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
robot_model_name: panda
name: ""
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
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
    wrench: []
world:
  collision_objects:
    - primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.5377813244910354, 0.7808808183325234, 0.2384723973722908]
          orientation: [0, 0, 0.3529245649681615, 0.9356517789445141]
      id: Can1
    - id: Cube
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      primitive_poses:
        - position: [0.2052345959323911, 1.04333066020217, 0.2884723973722907]
          orientation: [0, 0, -0.09516100661391515, 0.9954618942080236]
    - primitive_poses:
        - orientation: [0, 0, -0.08061912965073977, 0.9967449803908507]
          position: [0.9039878645451941, 1.108196975573392, 0.2884723973722907]
      id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - primitive_poses:
        - orientation: [0, 0, 0.269757638663782, 0.9629282509006268]
          position: [0.8391188928298912, 0.7785863362376406, 0.3384723973722908]
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      id: Object2
    - primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.711499011975914, 0.7026870967630601]
          position: [0.3045869379143811, 0.84802533594356, 0.3384723973722908]
      id: Object3
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, 0.7253167643991989, 0.688415275310969]
          position: [0.6079612439897405, 0.5627851083972217, 0.3384723973722908]
      id: Object4
    - id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, -0.2546118999972542, 0.9670433187710819]
          position: [0.6166023996546282, 1.138490591769137, 0.3384723973722908]
    - id: table_leg_left_back
      primitive_poses:
        - position: [0.5254494302643293, 1.837626675061692, -0.2115276026277093]
          orientation: [0, 0, 0.3529245649681615, 0.9356517789445141]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - id: table_leg_left_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [-0.1503502223313318, 1.243240580379469, -0.2115276026277093]
          orientation: [0, 0, 0.3529245649681615, 0.9356517789445141]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_back
      primitive_poses:
        - position: [1.648178720219638, 0.5611162201587763, -0.2115276026277093]
          orientation: [0, 0, 0.3529245649681615, 0.9356517789445141]
    - primitive_poses:
        - orientation: [0, 0, 0.3529245649681615, 0.9356517789445141]
          position: [0.9723790676239771, -0.03326987452344618, -0.2115276026277093]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_front
    - primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.3529245649681615, 0.9356517789445141]
          position: [0.7489142489441533, 0.9021784002691229, 0.1384723973722907]
      id: table_top