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
robot_model_name: panda
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.3010081369685458, 0.9536215714206161]
          position: [0.6302268428416236, 0.6542457174113308, 0.3078281112611148]
      id: Can1
    - id: Cube
      primitive_poses:
        - position: [0.2576323702779281, 0.8121450043499705, 0.3578281112611147]
          orientation: [0, 0, 0.7173505526354069, 0.6967124117120896]
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.3685193414862928, 0.9296200809742166]
          position: [1.067950458728901, 0.816536563967191, 0.3578281112611147]
      id: Object1
    - primitive_poses:
        - position: [0.9287869827683167, 0.5701837560914969, 0.4078281112611148]
          orientation: [0, 0, 0.7877175460719441, 0.6160365797664896]
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      id: Object2
    - primitive_poses:
        - orientation: [0, 0, 0.3026509043624405, 0.9531014794283958]
          position: [0.2416513368872097, 0.686326350568277, 0.4078281112611148]
      id: Object3
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object4
      primitive_poses:
        - position: [0.5862033147330071, 0.3306283267371461, 0.4078281112611148]
          orientation: [0, 0, 0.3271069392808325, 0.9449873281025126]
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object5
      primitive_poses:
        - orientation: [0, 0, -0.1150920991169423, 0.9933548251862754]
          position: [0.6675090591098589, 0.8274497498143193, 0.4078281112611148]
    - id: table_leg_left_back
      primitive_poses:
        - position: [0.6658967776717648, 1.673847151905636, -0.1421718887388853]
          orientation: [0, 0, 0.3010081369685458, 0.9536215714206161]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - id: table_leg_left_front
      primitive_poses:
        - orientation: [0, 0, 0.3010081369685458, 0.9536215714206161]
          position: [-0.07101260498994057, 1.15716101725023, -0.1421718887388853]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.3010081369685458, 0.9536215714206161]
          position: [1.64185947646531, 0.2819072068779711, -0.1421718887388853]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.9049500938036042, -0.2347789277774352, -0.1421718887388853]
          orientation: [0, 0, 0.3010081369685458, 0.9536215714206161]
      id: table_leg_right_front
    - primitive_poses:
        - orientation: [0, 0, 0.3010081369685458, 0.9536215714206161]
          position: [0.7854234357376846, 0.7195341120641006, 0.2078281112611147]
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      id: table_top