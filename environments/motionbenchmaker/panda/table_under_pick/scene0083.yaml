robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_model_name: panda
name: ""
world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.6922441110151454, 0.7216634193062933]
          position: [-0.1638138870534387, 0.8358089437296407, 0.3702732233895379]
    - id: Cube
      primitive_poses:
        - position: [-0.4560945362411144, 0.7603352437946987, 0.4202732233895379]
          orientation: [0, 0, 0.9479062236296667, 0.3185495113858193]
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - id: Object1
      primitive_poses:
        - position: [-0.2093645093870326, 1.413851761479223, 0.4202732233895379]
          orientation: [0, 0, 0.7461449056204854, 0.6657835833186311]
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.3562879044523716, 0.9343762246231107]
          position: [0.0579748046087053, 0.9773061997899748, 0.4702732233895379]
      id: Object2
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.3285949456115872, 0.9444709427602936]
          position: [-0.3410562258766295, 0.6519096907257197, 0.4702732233895379]
      id: Object3
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
    - id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [0.07856961860259992, 0.6087651616889969, 0.4702732233895379]
          orientation: [0, 0, 0.1621117346787816, 0.9867724081465981]
    - primitive_poses:
        - orientation: [0, 0, 0.330732943773871, 0.9437243876803595]
          position: [-0.4085784935860393, 1.150188733927685, 0.4702732233895379]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object5
    - primitive_poses:
        - orientation: [0, 0, 0.6922441110151455, 0.7216634193062933]
          position: [-0.9722429074820536, 1.558152736215529, -0.07972677661046215]
      id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - position: [-1.009679470858785, 0.6589316823458258, -0.07972677661046215]
          orientation: [0, 0, 0.6922441110151455, 0.7216634193062933]
      id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - orientation: [0, 0, 0.6922441110151455, 0.7216634193062933]
          position: [0.726285749827386, 1.487439227615036, -0.07972677661046215]
      id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_leg_right_front
      primitive_poses:
        - position: [0.6888491864506543, 0.5882181737453325, -0.07972677661046215]
          orientation: [0, 0, 0.6922441110151455, 0.7216634193062933]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - position: [-0.1416968605156996, 1.073185454980431, 0.2702732233895379]
          orientation: [0, 0, 0.6922441110151455, 0.7216634193062933]
      id: table_top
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