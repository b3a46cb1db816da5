world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.2619026497236441, 0.9650942969822868]
          position: [0.876244861748218, -0.3662646424199721, 0.2861336748761416]
    - primitive_poses:
        - position: [1.082736260391385, -0.01713496293295792, 0.3361336748761415]
          orientation: [0, 0, -0.19422550432559, 0.9809569070399934]
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      id: Cube
    - id: Object1
      primitive_poses:
        - position: [1.247655856554441, -0.6690012225391277, 0.3361336748761415]
          orientation: [0, 0, -0.533766729420188, 0.845631762982018]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - primitive_poses:
        - orientation: [0, 0, -0.1743050343150385, 0.9846917055669929]
          position: [0.8582321119695913, -0.7236283540175085, 0.3861336748761416]
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      id: Object2
    - primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      id: Object3
      primitive_poses:
        - orientation: [0, 0, -0.1173490724819024, 0.9930907285780274]
          position: [0.7769481727766266, -0.03839877985374357, 0.3861336748761416]
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object4
      primitive_poses:
        - orientation: [0, 0, -0.1584298459850249, 0.9873702364873884]
          position: [0.6590919360051328, -0.4996720715311837, 0.3861336748761416]
    - id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [1.074196446599585, -0.2326532679453963, 0.3861336748761416]
          orientation: [0, 0, -0.1253870749966713, 0.9921078980754963]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.844262408562274, -0.004061331153380032, -0.1638663251238585]
          orientation: [0, 0, -0.2619026497236441, 0.9650942969822868]
      id: table_leg_left_back
    - id: table_leg_left_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.2619026497236441, 0.9650942969822868]
          position: [1.067729804840352, 0.450908025349729, -0.1638663251238585]
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.9848758462786235, -1.470845138183676, -0.1638663251238585]
          orientation: [0, 0, -0.2619026497236441, 0.9650942969822868]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_front
      primitive_poses:
        - orientation: [0, 0, -0.2619026497236441, 0.9650942969822868]
          position: [0.2083432425567017, -1.015875781680567, -0.1638663251238585]
    - id: table_top
      primitive_poses:
        - position: [1.026302825559488, -0.5099685564169738, 0.1861336748761415]
          orientation: [0, 0, -0.2619026497236441, 0.9650942969822868]
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
robot_model_name: panda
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
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
name: ""