robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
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
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
name: ""
world:
  collision_objects:
    - primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.772486351823187, -0.3012798462407147, 0.2647064689951074]
          orientation: [0, 0, -0.2447030454096667, 0.9695980711445514]
      id: Can1
    - primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.5259262380507939, 0.8505301829622154]
          position: [0.9714895411765119, -0.004013931035913687, 0.3147064689951073]
      id: Cube
    - primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      id: Object1
      primitive_poses:
        - position: [1.376646579490675, -0.5077549630564739, 0.3147064689951073]
          orientation: [0, 0, -0.4796559639185812, 0.8774566406822257]
    - primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.09817572316463835, 0.9951690948683547]
          position: [0.995154869417303, -0.512424976399835, 0.3647064689951074]
      id: Object2
    - primitive_poses:
        - position: [0.7371180467741472, -0.08749566423133393, 0.3647064689951074]
          orientation: [0, 0, 0.31754061561792, 0.948244671713473]
      id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
    - primitive_poses:
        - orientation: [0, 0, 0.05840070230332058, 0.9982932224404205]
          position: [0.5901388784686441, -0.4642089783694363, 0.3647064689951074]
      id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - position: [1.029265271216013, -0.154055140112225, 0.3647064689951074]
          orientation: [0, 0, -0.6206890474308531, 0.7840568260013939]
      id: Object5
    - primitive_poses:
        - position: [1.792316388133016, 0.1394348997414869, -0.1852935310048927]
          orientation: [0, 0, -0.2447030454096667, 0.9695980711445514]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_back
    - primitive_poses:
        - position: [1.000099632911993, 0.5665093812398257, -0.1852935310048927]
          orientation: [0, 0, -0.2447030454096667, 0.9695980711445514]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_front
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.2447030454096667, 0.9695980711445514]
          position: [0.9856201453028202, -1.356974526787111, -0.1852935310048927]
      id: table_leg_right_back
    - id: table_leg_right_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [0.193403390081798, -0.9299000452887719, -0.1852935310048927]
          orientation: [0, 0, -0.2447030454096667, 0.9695980711445514]
    - primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      id: table_top
      primitive_poses:
        - orientation: [0, 0, -0.2447030454096667, 0.9695980711445514]
          position: [0.992859889107407, -0.3952325727736425, 0.1647064689951073]
robot_model_name: panda