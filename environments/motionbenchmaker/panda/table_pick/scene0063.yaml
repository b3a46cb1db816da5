name: ""
world:
  collision_objects:
    - primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.6871087543656418, 0.7265545813454735]
          position: [0.02079506652912981, 0.8616607836231945, 0.2007593741956706]
      id: Can1
    - primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      id: Cube
      primitive_poses:
        - position: [-0.3498716423571735, 0.708181975306426, 0.2507593741956706]
          orientation: [0, 0, 0.9887237730195193, 0.1497507952100617]
    - primitive_poses:
        - position: [-0.007003211742881543, 1.38445132026961, 0.2507593741956706]
          orientation: [0, 0, 0.6156828036954344, 0.787994089593145]
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      id: Object1
    - primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      id: Object2
      primitive_poses:
        - orientation: [0, 0, 0.9148313981844882, 0.4038359975235176]
          position: [0.2661795096776567, 1.053644031446743, 0.3007593741956706]
    - primitive_poses:
        - position: [-0.1496352547749087, 0.6648342703330921, 0.3007593741956706]
          orientation: [0, 0, 0.9995416531333989, 0.03027348099165754]
      id: Object3
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [0.1339553436131379, 0.5797731371010111, 0.3007593741956706]
          orientation: [0, 0, 0.7780195141377018, 0.6282401098472897]
      id: Object4
    - id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, 0.2317474344770482, 0.9727759899449134]
          position: [-0.2220976160147174, 0.9986285752030145, 0.3007593741956706]
    - id: table_leg_left_back
      primitive_poses:
        - orientation: [0, 0, 0.6871087543656418, 0.7265545813454735]
          position: [-0.8339719456211608, 1.552115430836313, -0.2492406258043294]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitive_poses:
        - position: [-0.884158753034534, 0.6535158067758235, -0.2492406258043294]
          orientation: [0, 0, 0.6871087543656418, 0.7265545813454735]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_front
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [0.8633828998264304, 1.457318127944386, -0.2492406258043294]
          orientation: [0, 0, 0.6871087543656418, 0.7265545813454735]
      id: table_leg_right_back
    - primitive_poses:
        - position: [0.8131960924130572, 0.5587185038838967, -0.2492406258043294]
          orientation: [0, 0, 0.6871087543656418, 0.7265545813454735]
      id: table_leg_right_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitive_poses:
        - position: [-0.01038792660405186, 1.055416967360105, 0.1007593741956705]
          orientation: [0, 0, 0.6871087543656418, 0.7265545813454735]
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      id: table_top
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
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