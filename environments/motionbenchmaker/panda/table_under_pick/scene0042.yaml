world:
  collision_objects:
    - primitive_poses:
        - position: [0.09910134709933927, 0.8357965483034295, 0.3874211845921492]
          orientation: [0, 0, 0.6174007041981164, 0.7866488228273592]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      id: Can1
    - primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.6485030765114599, 0.761212033375177]
          position: [-0.3080048025899489, 0.8459052941885954, 0.4374211845921492]
      id: Cube
    - id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - position: [0.2909943650488727, 1.260106316410947, 0.4374211845921492]
          orientation: [0, 0, 0.3603238498177666, 0.9328272740719493]
    - primitive_poses:
        - position: [0.3617377143764162, 0.9247362952605251, 0.4874211845921492]
          orientation: [0, 0, 0.3108528421455186, 0.9504580530092074]
      id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
    - primitive_poses:
        - position: [-0.2018640791470508, 0.7714921431317684, 0.4874211845921492]
          orientation: [0, 0, 0.02856437687071339, 0.999591954936607]
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      id: Object3
    - primitive_poses:
        - position: [0.3682079348429076, 0.6912613725945685, 0.4874211845921492]
          orientation: [0, 0, 0.6991745297589651, 0.7149510311457211]
      id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object5
      primitive_poses:
        - orientation: [0, 0, 0.7962191406238319, 0.6050083306073121]
          position: [0.06573168137899121, 1.077803438221118, 0.4874211845921492]
    - id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [-0.5463959796117388, 1.690756609595053, -0.06257881540785085]
          orientation: [0, 0, 0.6174007041981164, 0.7866488228273592]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_front
      primitive_poses:
        - position: [-0.7602654464319447, 0.8165370426886367, -0.06257881540785085]
          orientation: [0, 0, 0.6174007041981164, 0.7866488228273592]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_back
      primitive_poses:
        - position: [1.104907646767046, 1.286780950045775, -0.06257881540785085]
          orientation: [0, 0, 0.6174007041981164, 0.7866488228273592]
    - primitive_poses:
        - orientation: [0, 0, 0.6174007041981164, 0.7866488228273592]
          position: [0.8910381799468402, 0.4125613831393589, -0.06257881540785085]
      id: table_leg_right_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - id: table_top
      primitive_poses:
        - position: [0.1723211001675507, 1.051658996367206, 0.2874211845921492]
          orientation: [0, 0, 0.6174007041981164, 0.7866488228273592]
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
robot_model_name: panda
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
name: ""
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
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