name: ""
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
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
world:
  collision_objects:
    - primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.009355107353313411, 0.9999562400257362]
          position: [0.8513659316720144, 0.2178433327321546, 0.3492190194905033]
      id: Can1
    - primitive_poses:
        - orientation: [0, 0, -0.2984402100102848, 0.9544283320653348]
          position: [0.8004045404478329, 0.6130761928172022, 0.3992190194905032]
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      id: Cube
    - id: Object1
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.03020004005817191, 0.9995438747651274]
          position: [1.302849611377292, 0.2422506237905902, 0.3992190194905032]
    - id: Object2
      primitive_poses:
        - orientation: [0, 0, 0.4675543124676668, 0.8839643459398616]
          position: [1.008441546163486, -0.06287121257072503, 0.4492190194905032]
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
    - primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - position: [0.60230279075231, 0.397921746332617, 0.4492190194905032]
          orientation: [0, 0, 0.4327946244068693, 0.9014925474370362]
      id: Object3
    - primitive_poses:
        - orientation: [0, 0, 0.2588065541568036, 0.9659291731413239]
          position: [0.6032847157523842, 0.03940134701767811, 0.4492190194905032]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object4
    - id: Object5
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - position: [0.9802218953582982, 0.3634240226237139, 0.4492190194905032]
          orientation: [0, 0, 0.5998563456834269, 0.80010772058725]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.009355107353313411, 0.9999562400257364]
          position: [1.48742653746327, 1.049301911508847, -0.1007809805094968]
      id: table_leg_left_back
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.009355107353313411, 0.9999562400257364]
          position: [0.5875840699237349, 1.032463455155546, -0.1007809805094968]
      id: table_leg_left_front
    - primitive_poses:
        - orientation: [0, 0, 0.009355107353313411, 0.9999562400257364]
          position: [1.519232510575061, -0.65040052717694, -0.1007809805094968]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_back
    - primitive_poses:
        - position: [0.6193900430355267, -0.6672389835302415, -0.1007809805094968]
          orientation: [0, 0, 0.009355107353313411, 0.9999562400257364]
      id: table_leg_right_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      id: table_top
      primitive_poses:
        - orientation: [0, 0, 0.009355107353313411, 0.9999562400257364]
          position: [1.053408290249398, 0.1910314639893028, 0.2492190194905032]
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_model_name: panda