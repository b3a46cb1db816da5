world:
  collision_objects:
    - id: Can1
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.9051751138867813, 0.1318727280055799, 0.3861104220012169]
          orientation: [0, 0, 0.06970407845303854, 0.9975677127127826]
    - id: Cube
      primitive_poses:
        - position: [0.6822432643683627, 0.4850776551940806, 0.4361104220012169]
          orientation: [0, 0, -0.1758018218758045, 0.984425578408621]
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - id: Object1
      primitive_poses:
        - orientation: [0, 0, 0.0935352670561948, 0.9956159670358478]
          position: [1.427579328609043, 0.2633073727434789, 0.4361104220012169]
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
    - primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      id: Object2
      primitive_poses:
        - orientation: [0, 0, -0.1902856064967197, 0.9817287751513529]
          position: [1.217285862515284, 0.02889836927889311, 0.4861104220012169]
    - id: Object3
      primitive_poses:
        - position: [0.6244734186432362, 0.3420357194127941, 0.4861104220012169]
          orientation: [0, 0, 0.6774577523218086, 0.7355616859374087]
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
    - id: Object4
      primitive_poses:
        - position: [0.728145201380494, -0.06218338457142447, 0.4861104220012169]
          orientation: [0, 0, -0.1962544172962522, 0.9805530091186854]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - primitive_poses:
        - position: [1.095690638238537, 0.3460481355406284, 0.4861104220012169]
          orientation: [0, 0, 0.05531556232184404, 0.9984689221828681]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object5
    - primitive_poses:
        - position: [1.424157962073888, 1.10516256257314, -0.06388957799878311]
          orientation: [0, 0, 0.06970407845303854, 0.9975677127127826]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_back
    - id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.06970407845303854, 0.9975677127127826]
          position: [0.5329035474692657, 0.9800003939766695, -0.06388957799878311]
    - id: table_leg_right_back
      primitive_poses:
        - position: [1.660575391644998, -0.5783179983467034, -0.06388957799878311]
          orientation: [0, 0, 0.06970407845303854, 0.9975677127127826]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_front
      primitive_poses:
        - orientation: [0, 0, 0.06970407845303854, 0.9975677127127826]
          position: [0.7693209770403756, -0.7034801669431734, -0.06388957799878311]
    - id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.06970407845303854, 0.9975677127127826]
          position: [1.096739469557132, 0.2008411978149832, 0.2861104220012168]
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
robot_model_name: panda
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