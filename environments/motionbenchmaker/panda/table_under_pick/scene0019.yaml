robot_state:
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
name: ""
world:
  collision_objects:
    - primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.04551882927275085, 0.9989634809049018]
          position: [0.8332918877288312, 0.1787206461410247, 0.2637174797698608]
    - primitive_poses:
        - position: [0.7094211680475083, 0.5533489304784098, 0.3137174797698608]
          orientation: [0, 0, 0.0920263037385098, 0.995756576388139]
      id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
    - primitive_poses:
        - orientation: [0, 0, -0.5663793473970801, 0.8241446686365553]
          position: [1.391869181024587, 0.2366420414763493, 0.3137174797698608]
      id: Object1
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
    - id: Object2
      primitive_poses:
        - orientation: [0, 0, 0.6334646008306498, 0.7737716714215284]
          position: [1.135998723299624, 0.04943031618998173, 0.3637174797698608]
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
    - id: Object3
      primitive_poses:
        - position: [0.7270514193603338, 0.4109891598094839, 0.3637174797698608]
          orientation: [0, 0, -0.4341084993332608, 0.9008605945464727]
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object4
      primitive_poses:
        - orientation: [0, 0, 0.3092904453478146, 0.9509676232220267]
          position: [0.6056058822109235, -0.1076228341831548, 0.3637174797698608]
    - id: Object5
      primitive_poses:
        - orientation: [0, 0, 0.3955217030825274, 0.9184566306531284]
          position: [0.9554331144042243, 0.4443826571781753, 0.3637174797698608]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.44345166614285, 1.079745390814475, -0.1862825202301392]
          orientation: [0, 0, 0.04551882927275085, 0.9989634809049018]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.04551882927275085, 0.9989634809049018]
          position: [0.547181201015901, 0.9978964241678334, -0.1862825202301392]
      id: table_leg_left_front
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [1.598055269808729, -0.6132099322030948, -0.1862825202301392]
          orientation: [0, 0, 0.04551882927275085, 0.9989634809049018]
      id: table_leg_right_back
    - primitive_poses:
        - position: [0.7017848046817796, -0.6950588988497365, -0.1862825202301392]
          orientation: [0, 0, 0.04551882927275085, 0.9989634809049018]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_front
    - primitive_poses:
        - orientation: [0, 0, 0.04551882927275085, 0.9989634809049018]
          position: [1.072618235412315, 0.1923432459823693, 0.1637174797698607]
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      id: table_top
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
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