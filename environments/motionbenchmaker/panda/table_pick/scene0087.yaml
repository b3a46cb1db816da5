robot_model_name: panda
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
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [0.2345942087518629, 0.9161195768173592, 0.3971409030117085]
          orientation: [0, 0, 0.5144711887640505, 0.8575076652320401]
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.4346807641628311, 0.9005846063901033]
          position: [-0.1037401558270538, 1.060083158041764, 0.4471409030117084]
      id: Cube
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - primitive_poses:
        - position: [0.5607488041906833, 1.286576496748769, 0.4471409030117084]
          orientation: [0, 0, 0.8848574228493894, 0.4658619336545292]
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      id: Object1
    - id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - orientation: [0, 0, 0.1685250043426817, 0.9856973789715072]
          position: [0.4339121366738881, 0.9590878789313039, 0.4971409030117084]
    - primitive_poses:
        - position: [-0.04402363334132353, 0.8711813294608435, 0.4971409030117084]
          orientation: [0, 0, 0.9284507216955848, 0.371455592746896]
      id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
    - id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, 0.882074460451685, 0.4711100149846836]
          position: [0.389764501522308, 0.6476744827550871, 0.4971409030117084]
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - position: [0.07012349749871494, 1.109683331659665, 0.4971409030117084]
          orientation: [0, 0, 0.6827053234800963, 0.7306938081658672]
      id: Object5
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_back
      primitive_poses:
        - orientation: [0, 0, 0.5144711887640505, 0.8575076652320401]
          position: [-0.1828196082807324, 1.859507516335232, -0.05285909698829158]
    - id: table_leg_left_front
      primitive_poses:
        - orientation: [0, 0, 0.5144711887640505, 0.8575076652320401]
          position: [-0.606394520957801, 1.065414138104048, -0.05285909698829158]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_leg_right_back
      primitive_poses:
        - position: [1.317134550600393, 1.059421570167436, -0.05285909698829158]
          orientation: [0, 0, 0.5144711887640505, 0.8575076652320401]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_front
      primitive_poses:
        - position: [0.8935596379233239, 0.2653281919362521, -0.05285909698829158]
          orientation: [0, 0, 0.5144711887640505, 0.8575076652320401]
    - primitive_poses:
        - orientation: [0, 0, 0.5144711887640505, 0.8575076652320401]
          position: [0.3553700148212958, 1.062417854135742, 0.2971409030117084]
      id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
robot_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    joint_names: [virtual_joint]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
name: ""