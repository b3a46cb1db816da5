robot_model_name: panda
name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [0.2925321078621471, -0.8802778582768517, 0.32777247131258]
          orientation: [0, 0, -0.6240397117685919, 0.7813926273876487]
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.6739586554191513, 0.7387690645835204]
          position: [0.6922304011190081, -0.7249953153718884, 0.37777247131258]
      id: Cube
    - id: Object1
      primitive_poses:
        - orientation: [0, 0, -0.7055282967095051, 0.7086817498300521]
          position: [0.4688279101211364, -1.386434853226515, 0.37777247131258]
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
    - primitive_poses:
        - position: [0.0999404720290713, -1.133170601063119, 0.42777247131258]
          orientation: [0, 0, 0.005993658999672542, 0.9999820378645786]
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      id: Object2
    - primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      id: Object3
      primitive_poses:
        - position: [0.5146603811640188, -0.6927597498298945, 0.42777247131258]
          orientation: [0, 0, -0.2464262361891946, 0.9691615500615093]
    - id: Object4
      primitive_poses:
        - position: [0.10035135298517, -0.7889307457335102, 0.42777247131258]
          orientation: [0, 0, -0.855140684106948, 0.5183959976553651]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - primitive_poses:
        - position: [0.4365706204994049, -1.097285911698612, 0.42777247131258]
          orientation: [0, 0, -0.2007871269303648, 0.9796348961011186]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object5
    - primitive_poses:
        - position: [1.239209952648688, -1.338635113944077, -0.12222752868742]
          orientation: [0, 0, -0.6240397117685919, 0.7813926273876487]
      id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_leg_left_front
      primitive_poses:
        - orientation: [0, 0, -0.6240397117685919, 0.7813926273876487]
          position: [1.040175964004297, -0.4609190599925136, -0.12222752868742]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitive_poses:
        - position: [-0.4186981492598211, -1.714588203605705, -0.12222752868742]
          orientation: [0, 0, -0.6240397117685919, 0.7813926273876487]
      id: table_leg_right_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - id: table_leg_right_front
      primitive_poses:
        - position: [-0.6177321379042121, -0.836872149654141, -0.12222752868742]
          orientation: [0, 0, -0.6240397117685919, 0.7813926273876487]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - position: [0.3107389073722381, -1.087753631799109, 0.2277724713125799]
          orientation: [0, 0, -0.6240397117685919, 0.7813926273876487]
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      id: table_top
robot_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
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