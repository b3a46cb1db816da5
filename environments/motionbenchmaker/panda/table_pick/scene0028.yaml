fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
robot_model_name: panda
world:
  collision_objects:
    - id: Can1
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.9151820525667463, 0.07454506396462236, 0.2628387835118905]
          orientation: [0, 0, 0.01836546222398514, 0.9998313406756659]
    - id: Cube
      primitive_poses:
        - position: [0.8036075775997982, 0.5144281992136956, 0.3128387835118904]
          orientation: [0, 0, 0.1367461596985137, 0.9906061214265278]
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
    - id: Object1
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.4888314466255124, 0.8723782532766443]
          position: [1.446591427590423, 0.1975376383631988, 0.3128387835118904]
    - primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - position: [1.173846935090154, -0.008252987484451357, 0.3628387835118905]
          orientation: [0, 0, 0.2944209048021685, 0.9556758502836997]
      id: Object2
    - primitive_poses:
        - orientation: [0, 0, 0.2641008967268479, 0.9644950577105488]
          position: [0.7626166003854442, 0.3665100482353908, 0.3628387835118905]
      id: Object3
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
    - primitive_poses:
        - position: [0.6639599322529807, -0.09903983171782492, 0.3628387835118905]
          orientation: [0, 0, 0.008037199874179658, 0.9999677011874847]
      id: Object4
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [1.205062344445148, 0.2667515724039693, 0.3628387835118905]
          orientation: [0, 0, -0.4839545425876922, 0.8750931383051392]
    - primitive_poses:
        - orientation: [0, 0, 0.01836546222398514, 0.9998313406756659]
          position: [1.552955300288721, 0.9603247875809882, -0.1871612164881095]
      id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.01836546222398514, 0.9998313406756659]
          position: [0.6535624226535818, 0.9272725310894245, -0.1871612164881095]
    - primitive_poses:
        - orientation: [0, 0, 0.01836546222398514, 0.9998313406756659]
          position: [1.615387340328341, -0.7385284257298296, -0.1871612164881095]
      id: table_leg_right_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.01836546222398514, 0.9998313406756659]
          position: [0.715994462693202, -0.7715806822213933, -0.1871612164881095]
      id: table_leg_right_front
    - primitive_poses:
        - orientation: [0, 0, 0.01836546222398514, 0.9998313406756659]
          position: [1.134474881490962, 0.09437205267979751, 0.1628387835118904]
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      id: table_top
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