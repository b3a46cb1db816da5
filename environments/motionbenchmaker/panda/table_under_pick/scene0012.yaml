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
robot_state:
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.05147340174992834, 0.9986743658031333]
          position: [0.952245160058668, 0.06921172233726586, 0.302977592878917]
    - primitive_poses:
        - orientation: [0, 0, 0.3673894425541095, 0.9300672005289622]
          position: [0.806452535832101, 0.5603057329384346, 0.3529775928789169]
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      id: Cube
    - primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - orientation: [0, 0, 0.5948707960878467, 0.8038213333582356]
          position: [1.441233758810107, 0.07327952683817407, 0.3529775928789169]
      id: Object1
    - primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      id: Object2
      primitive_poses:
        - orientation: [0, 0, -0.3907818261185215, 0.9204833319378867]
          position: [1.187187076006454, -0.06080364499386837, 0.402977592878917]
    - primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      id: Object3
      primitive_poses:
        - position: [0.6974528558580143, 0.3834677464466689, 0.402977592878917]
          orientation: [0, 0, -0.5708480049625965, 0.821055756468599]
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object4
      primitive_poses:
        - orientation: [0, 0, 0.1250888994711032, 0.9921455373225787]
          position: [0.7860247375617555, -0.1517450604336642, 0.402977592878917]
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object5
      primitive_poses:
        - position: [1.2362759938981, 0.2215207149198484, 0.402977592878917]
          orientation: [0, 0, -0.6152735404844994, 0.7883136878043341]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_back
      primitive_poses:
        - orientation: [0, 0, -0.05147340174992834, 0.9986743658031333]
          position: [1.678272480443181, 0.8494064020587406, -0.1470224071210831]
    - id: table_leg_left_front
      primitive_poses:
        - position: [0.7830416004010579, 0.9419357023857519, -0.1470224071210831]
          orientation: [0, 0, -0.05147340174992834, 0.9986743658031333]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.05147340174992834, 0.9986743658031333]
          position: [1.503494913158826, -0.841585260243047, -0.1470224071210831]
      id: table_leg_right_back
    - id: table_leg_right_front
      primitive_poses:
        - orientation: [0, 0, -0.05147340174992834, 0.9986743658031333]
          position: [0.6082640331167033, -0.7490559599160358, -0.1470224071210831]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.05147340174992834, 0.9986743658031333]
          position: [1.143268256779942, 0.05017522107135237, 0.2029775928789169]
      id: table_top
name: ""
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world