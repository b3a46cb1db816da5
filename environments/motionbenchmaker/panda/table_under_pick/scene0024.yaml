world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.1901097164764454, 0.9817628510497052]
          position: [0.856452586167875, -0.185553424182091, 0.294648519804219]
    - id: Cube
      primitive_poses:
        - position: [0.8305960087639875, 0.2140890099653837, 0.3446485198042189]
          orientation: [0, 0, -0.5709075064010888, 0.8210143842435957]
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - id: Object1
      primitive_poses:
        - orientation: [0, 0, 0.2349719473161614, 0.9720021522478491]
          position: [1.390328643757854, -0.3514290720095412, 0.3446485198042189]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - id: Object2
      primitive_poses:
        - position: [1.058582881780576, -0.4463588442741705, 0.3946485198042189]
          orientation: [0, 0, -0.316919424087743, 0.9484524651430314]
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
    - id: Object3
      primitive_poses:
        - orientation: [0, 0, 0.07877008779670865, 0.99689280931728]
          position: [0.7155913022112871, 0.1146346590310708, 0.3946485198042189]
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
    - primitive_poses:
        - orientation: [0, 0, -0.6037757954340675, 0.7971541813526157]
          position: [0.6109859517272167, -0.3517995995261209, 0.3946485198042189]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object4
    - primitive_poses:
        - orientation: [0, 0, -0.8032269970875502, 0.5956730572635601]
          position: [1.208493981627503, -0.06824250480675786, 0.3946485198042189]
      id: Object5
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.1901097164764454, 0.9817628510497052]
          position: [1.747180821373283, 0.3262981213562174, -0.1553514801957811]
    - id: table_leg_left_front
      primitive_poses:
        - position: [0.912235889111041, 0.6622549044245165, -0.1553514801957811]
          orientation: [0, 0, -0.1901097164764454, 0.9817628510497052]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - id: table_leg_right_back
      primitive_poses:
        - position: [1.112595786688718, -1.250820084028017, -0.1553514801957811]
          orientation: [0, 0, -0.1901097164764454, 0.9817628510497052]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitive_poses:
        - orientation: [0, 0, -0.1901097164764454, 0.9817628510497052]
          position: [0.2776508544264761, -0.9148633009597182, -0.1553514801957811]
      id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.1901097164764454, 0.9817628510497052]
          position: [1.01241583789988, -0.2942825898017505, 0.1946485198042189]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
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
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
robot_model_name: panda
name: ""