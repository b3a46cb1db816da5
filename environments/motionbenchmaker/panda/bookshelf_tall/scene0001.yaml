fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
name: ""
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
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    twist: []
world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4220889726278536, 1.013326674029394, 0.6799999999999999]
          orientation: [0, 0, 0.5307980692936275, 0.8474983242662829]
    - id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4356083481018224, 0.784471408365997, 0.6799999999999999]
          orientation: [0, 0, 0.5307980692936275, 0.8474983242662829]
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.02990643173412699, 0.7880285635228469, 0.6799999999999999]
          orientation: [0, 0, 0.5307980692936275, 0.8474983242662829]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5630497409955773, 0.9449369088030931, 0.08000000000000007]
          orientation: [0, 0, 0.5307980692936275, 0.8474983242662829]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4292527614666601, 0.7875549406344952, 0.08000000000000007]
          orientation: [0, 0, 0.5307980692936275, 0.8474983242662829]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.3317460497367507, 0.6125660672006021, 0.08000000000000007]
          orientation: [0, 0, 0.5307980692936275, 0.8474983242662829]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5110263434940255, 0.9701770375467466, 0.3800000000000001]
          orientation: [0, 0, 0.5307980692936275, 0.8474983242662829]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.02531960695836744, 0.9835306998746576, 0.3800000000000001]
          orientation: [0, 0, 0.5307980692936275, 0.8474983242662829]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5528563639447821, 0.5052902439137068, 0.3800000000000001]
          orientation: [0, 0, 0.5307980692936275, 0.8474983242662829]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.4876412092940867, 1.092670818098482, 0]
          orientation: [0, 0, 0.5307980692936275, 0.8474983242662828]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.4876412092940867, 1.092670818098482, 0.3]
          orientation: [0, 0, 0.5307980692936275, 0.8474983242662828]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.4876412092940867, 1.092670818098482, 0.6000000000000001]
          orientation: [0, 0, 0.5307980692936275, 0.8474983242662828]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.4876412092940867, 1.092670818098482, 0.9000000000000001]
          orientation: [0, 0, 0.5307980692936275, 0.8474983242662828]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [0.9374916835442142, 0.874417408464324, 0.12]
          orientation: [0, 0, 0.5307980692936275, 0.8474983242662828]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [0.03779073504395922, 1.310924227732639, 0.12]
          orientation: [0, 0, 0.5307980692936275, 0.8474983242662828]