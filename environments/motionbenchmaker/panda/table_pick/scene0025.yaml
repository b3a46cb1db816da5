robot_model_name: panda
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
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
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
name: ""
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [0.5133283376293507, 0.7738926019031649, 0.3466594166941945]
          orientation: [0, 0, 0.4658136148931705, 0.8848828601459952]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
    - id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      primitive_poses:
        - orientation: [0, 0, 0.6443795623889729, 0.7647058124373031]
          position: [0.08709131856770824, 1.006654111806484, 0.3966594166941945]
    - id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - orientation: [0, 0, 0.05540731033861832, 0.9984638350791881]
          position: [0.8072030024991365, 1.124046721890161, 0.3966594166941945]
    - id: Object2
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.09271995513841175, 0.9956922265033161]
          position: [0.777928278450722, 0.7789515679865747, 0.4466594166941945]
    - primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      id: Object3
      primitive_poses:
        - position: [0.1632920204463026, 0.7522492416720071, 0.4466594166941945]
          orientation: [0, 0, 0.7450845473190125, 0.6669700273223841]
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, 0.3980846602176163, 0.9173486814180445]
          position: [0.4070663229854992, 0.4630492302812509, 0.4466594166941945]
      id: Object4
    - primitive_poses:
        - orientation: [0, 0, 0.9062400701346295, 0.4227634507409336]
          position: [0.5127571793679935, 1.09169223319055, 0.4466594166941945]
      id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.4658136148931706, 0.8848828601459953]
          position: [0.1501663290455292, 1.770186324021411, -0.1033405833058056]
    - id: table_leg_left_front
      primitive_poses:
        - position: [-0.3592654880787534, 1.028243453106505, -0.1033405833058056]
          orientation: [0, 0, 0.4658136148931706, 0.8848828601459953]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_leg_right_back
      primitive_poses:
        - orientation: [0, 0, 0.4658136148931706, 0.8848828601459953]
          position: [1.551613974107017, 0.8079262250088771, -0.1033405833058056]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_leg_right_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [1.042182156982734, 0.06598335409397192, -0.1033405833058056]
          orientation: [0, 0, 0.4658136148931706, 0.8848828601459953]
    - primitive_poses:
        - position: [0.5961742430141317, 0.9180848390576913, 0.2466594166941944]
          orientation: [0, 0, 0.4658136148931706, 0.8848828601459953]
      id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]