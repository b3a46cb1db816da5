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
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.07454083531913698, 0.9972179620674335]
          position: [1.175112409779046, 0.2868609132369037, 0.6799999999999999]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
    - primitive_poses:
        - position: [1.006726583259556, 0.06162324749095172, 0.6799999999999999]
          orientation: [0, 0, 0.07454083531913698, 0.9972179620674335]
      id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.07454083531913698, 0.9972179620674335]
          position: [0.7765517214421662, 0.2473875322234984, 0.6799999999999999]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can3
    - id: Can4
      primitive_poses:
        - position: [1.193434498540528, 0.1649879274959322, 0.08000000000000007]
          orientation: [0, 0, 0.07454083531913698, 0.9972179620674335]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [1.010151948702011, 0.03883875391270881, 0.08000000000000007]
          orientation: [0, 0, 0.07454083531913698, 0.9972179620674335]
      id: Can5
    - id: Can6
      primitive_poses:
        - orientation: [0, 0, 0.07454083531913698, 0.9972179620674335]
          position: [0.7585995393929339, 0.3668000105379199, 0.08000000000000007]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can7
      primitive_poses:
        - position: [1.179600355221376, 0.2570084592934835, 0.3800000000000001]
          orientation: [0, 0, 0.07454083531913698, 0.9972179620674335]
    - id: Can8
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.07454083531913698, 0.9972179620674335]
          position: [0.9443422766029251, 0.4765847627744775, 0.3800000000000001]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7550345566894118, 0.3905131958547899, 0.3800000000000001]
          orientation: [0, 0, 0.07454083531913698, 0.9972179620674335]
      id: Can9
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.07454083531913698, 0.9972179620674335]
          position: [1.300675460448007, 0.1242981206843487, 0]
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      id: shelf_middle_bottom
      primitive_poses:
        - orientation: [0, 0, 0.07454083531913698, 0.9972179620674335]
          position: [1.300675460448007, 0.1242981206843487, 0.3]
    - primitive_poses:
        - orientation: [0, 0, 0.07454083531913698, 0.9972179620674335]
          position: [1.300675460448007, 0.1242981206843487, 0.6000000000000001]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.07454083531913698, 0.9972179620674335]
          position: [1.300675460448007, 0.1242981206843487, 0.9000000000000001]
      id: shelf_top
    - primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
      id: side_left
      primitive_poses:
        - orientation: [0, 0, 0.07454083531913698, 0.9972179620674335]
          position: [1.375008920335761, -0.3701455431855766, 0.12]
    - primitive_poses:
        - position: [1.226342000560253, 0.618741784554274, 0.12]
          orientation: [0, 0, 0.07454083531913698, 0.9972179620674335]
      id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]