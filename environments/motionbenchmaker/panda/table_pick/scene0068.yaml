robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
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
robot_model_name: panda
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.5728834937207632, 0.8196368114124036]
          position: [0.174277809750651, 0.8873923431422701, 0.3794118044703633]
      id: Can1
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.5430256696740605, 0.8397160961152512]
          position: [-0.2051921677502649, 0.9527840076167136, 0.4294118044703632]
      id: Cube
    - primitive_poses:
        - orientation: [0, 0, 0.8978617322219458, 0.4402775372550896]
          position: [0.5009787959596621, 1.42257418739149, 0.4294118044703632]
      id: Object1
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
    - primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - position: [0.5534147250085262, 0.9485904456125549, 0.4794118044703632]
          orientation: [0, 0, 0.7695926076924285, 0.6385352129563157]
      id: Object2
    - primitive_poses:
        - orientation: [0, 0, 0.4066965224436869, 0.913563319443273]
          position: [-0.0506091597321276, 0.7183083108501255, 0.4794118044703632]
      id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object4
      primitive_poses:
        - position: [0.3951215134947725, 0.5371400535355197, 0.4794118044703632]
          orientation: [0, 0, 0.1352070443232435, 0.9908173672102102]
    - id: Object5
      primitive_poses:
        - orientation: [0, 0, 0.3243599885937897, 0.945933717445063]
          position: [0.1402212382167429, 1.233997931277791, 0.4794118044703632]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.5728834937207633, 0.8196368114124036]
          position: [-0.3474266105747252, 1.815735982934565, -0.07058819552963683]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_front
      primitive_poses:
        - position: [-0.656674715294851, 0.9705344627472136, -0.07058819552963683]
          orientation: [0, 0, 0.5728834937207633, 0.8196368114124036]
    - primitive_poses:
        - position: [1.249065149779161, 1.231600674018772, -0.07058819552963683]
          orientation: [0, 0, 0.5728834937207633, 0.8196368114124036]
      id: table_leg_right_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.5728834937207633, 0.8196368114124036]
          position: [0.9398170450590352, 0.3863991538314203, -0.07058819552963683]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_front
    - primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.5728834937207633, 0.8196368114124036]
          position: [0.296195217242155, 1.101067568382993, 0.2794118044703632]
      id: table_top
name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]