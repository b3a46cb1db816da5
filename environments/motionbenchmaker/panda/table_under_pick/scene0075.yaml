robot_model_name: panda
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.6755577744378165, 0.7373070550297373]
          position: [-0.02676918586691493, 0.8688785047643691, 0.2962673818490351]
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
    - id: Cube
      primitive_poses:
        - position: [-0.3339123230342487, 0.9206694859290512, 0.346267381849035]
          orientation: [0, 0, 0.9943841206358133, 0.1058310948036552]
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - id: Object1
      primitive_poses:
        - position: [-0.01192252152799822, 1.348437764106748, 0.346267381849035]
          orientation: [0, 0, 0.420686554384144, 0.9072060531987187]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - primitive_poses:
        - orientation: [0, 0, 0.8882364881538558, 0.4593864833798499]
          position: [0.2368565732191015, 1.054822696706823, 0.396267381849035]
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      id: Object2
    - primitive_poses:
        - position: [-0.2324928271688361, 0.6914593890322974, 0.396267381849035]
          orientation: [0, 0, 0.3142898753218808, 0.9493270639090389]
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      id: Object3
    - primitive_poses:
        - orientation: [0, 0, 0.2056192002997671, 0.978632078192864]
          position: [0.1615124557018318, 0.631128497201317, 0.396267381849035]
      id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - primitive_poses:
        - position: [-0.264102761481431, 1.075897985102511, 0.396267381849035]
          orientation: [0, 0, 0.2485589000872699, 0.9686167834532945]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object5
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [-0.8182349935552504, 1.628516228832704, -0.153732618150965]
          orientation: [0, 0, 0.6755577744378166, 0.7373070550297373]
      id: table_leg_left_back
    - primitive_poses:
        - orientation: [0, 0, 0.6755577744378166, 0.7373070550297373]
          position: [-0.8967540416691738, 0.7319479051209623, -0.153732618150965]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_front
    - primitive_poses:
        - orientation: [0, 0, 0.6755577744378166, 0.7373070550297373]
          position: [0.8752829512335958, 1.480202471284183, -0.153732618150965]
      id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - position: [0.7967639031196724, 0.5836341475724404, -0.153732618150965]
          orientation: [0, 0, 0.6755577744378166, 0.7373070550297373]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_front
    - primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      id: table_top
      primitive_poses:
        - position: [-0.01073554521778901, 1.106075188202573, 0.196267381849035]
          orientation: [0, 0, 0.6755577744378166, 0.7373070550297373]
robot_state:
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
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
name: ""