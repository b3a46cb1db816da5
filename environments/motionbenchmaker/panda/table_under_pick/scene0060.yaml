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
name: ""
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_model_name: panda
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - position: [0.3579441932337975, 0.8241990439178317, 0.3174429812460479]
          orientation: [0, 0, 0.4882246417221231, 0.8727179952397593]
      id: Can1
    - id: Cube
      primitive_poses:
        - orientation: [0, 0, 0.8497106397572369, 0.5272493041089263]
          position: [0.06568875326312751, 0.9342700490651332, 0.3674429812460478]
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
    - id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - orientation: [0, 0, 0.5370456781377639, 0.8435531634660315]
          position: [0.5606410517400167, 1.166140872103844, 0.3674429812460478]
    - primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      id: Object2
      primitive_poses:
        - position: [0.5781395387948999, 0.8815751673510006, 0.4174429812460478]
          orientation: [0, 0, -0.1479699466154764, 0.9889918578525372]
    - primitive_poses:
        - position: [0.116034115276356, 0.7229741455311871, 0.4174429812460478]
          orientation: [0, 0, 0.2402256724401202, 0.9707170681000166]
      id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, 0.498797018082269, 0.8667188325819607]
          position: [0.4318901859445523, 0.4446607429046927, 0.4174429812460478]
      id: Object4
    - primitive_poses:
        - orientation: [0, 0, 0.3186671929708257, 0.9478666679043496]
          position: [0.4025035124364879, 1.077777061440183, 0.4174429812460478]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object5
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.4882246417221231, 0.8727179952397593]
          position: [-0.009081804379246314, 1.775457845164115, -0.1325570187539522]
      id: table_leg_left_back
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_front
      primitive_poses:
        - orientation: [0, 0, 0.4882246417221231, 0.8727179952397593]
          position: [-0.4800278629667945, 1.008509470173429, -0.1325570187539522]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.4882246417221231, 0.8727179952397593]
          position: [1.439598459492049, 0.8858930678320801, -0.1325570187539522]
      id: table_leg_right_back
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_front
      primitive_poses:
        - orientation: [0, 0, 0.4882246417221231, 0.8727179952397593]
          position: [0.968652400904501, 0.1189446928413942, -0.1325570187539522]
    - id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - position: [0.4797852982626274, 0.947201269002755, 0.2174429812460478]
          orientation: [0, 0, 0.4882246417221231, 0.8727179952397593]