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
name: ""
robot_model_name: panda
world:
  collision_objects:
    - id: Can1
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.7309249117513406, -0.4853140724965595, 0.3060583458812449]
          orientation: [0, 0, -0.3397849156813909, 0.9405031690937515]
    - primitive_poses:
        - orientation: [0, 0, -0.6603030381724934, 0.7509992661648709]
          position: [0.871229357249683, -0.1408031105327739, 0.3560583458812449]
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      id: Cube
    - id: Object1
      primitive_poses:
        - position: [1.10430275747195, -0.8088866932667179, 0.3560583458812449]
          orientation: [0, 0, 0.06096767929927992, 0.9981397407582067]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      id: Object2
      primitive_poses:
        - position: [0.7777515011134986, -0.92430973690886, 0.4060583458812449]
          orientation: [0, 0, -0.7911839792411279, 0.6115782133073205]
    - primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      id: Object3
      primitive_poses:
        - position: [0.692123468550236, -0.2721102359533443, 0.4060583458812449]
          orientation: [0, 0, -0.7456277864484707, 0.6663626670784862]
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object4
      primitive_poses:
        - position: [0.3641323454744181, -0.5141945923950388, 0.4060583458812449]
          orientation: [0, 0, -0.7213942262146346, 0.6925246352182634]
    - primitive_poses:
        - position: [1.123110103527492, -0.4746791671257476, 0.4060583458812449]
          orientation: [0, 0, 0.279484200839977, 0.9601502910903268]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object5
    - primitive_poses:
        - position: [1.781578186943901, -0.2878994286309708, -0.1439416541187552]
          orientation: [0, 0, -0.3397849156813909, 0.9405031690937518]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_back
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_front
      primitive_poses:
        - orientation: [0, 0, -0.3397849156813909, 0.9405031690937518]
          position: [1.089395007008199, 0.2873243933845116, -0.1439416541187552]
    - primitive_poses:
        - position: [0.6950443009146567, -1.595356546287297, -0.1439416541187552]
          orientation: [0, 0, -0.3397849156813909, 0.9405031690937518]
      id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - orientation: [0, 0, -0.3397849156813909, 0.9405031690937518]
          position: [0.002861120978954468, -1.020132724271815, -0.1439416541187552]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_front
    - id: table_top
      primitive_poses:
        - orientation: [0, 0, -0.3397849156813909, 0.9405031690937518]
          position: [0.892219653961428, -0.6540160764513928, 0.2060583458812448]
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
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