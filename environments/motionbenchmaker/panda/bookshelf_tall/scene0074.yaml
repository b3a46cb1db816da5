world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.9204373643213563, 0.84362992759181, 0.6799999999999999]
          orientation: [0, 0, 0.4457500197122741, 0.8951574833103432]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can2
      primitive_poses:
        - position: [0.9594514593138587, 0.5635532230800844, 0.6799999999999999]
          orientation: [0, 0, 0.4457500197122741, 0.8951574833103432]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.5713526407317634, 0.605999741217643, 0.6799999999999999]
          orientation: [0, 0, 0.4457500197122741, 0.8951574833103432]
      id: Can3
    - id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.8283696735320034, 0.9131524528808368, 0.08000000000000007]
          orientation: [0, 0, 0.4457500197122741, 0.8951574833103432]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can5
      primitive_poses:
        - orientation: [0, 0, 0.4457500197122741, 0.8951574833103432]
          position: [0.6339009216838939, 0.809384255564858, 0.08000000000000007]
    - primitive_poses:
        - orientation: [0, 0, 0.4457500197122741, 0.8951574833103432]
          position: [0.3262087035766805, 0.7911138178735851, 0.08000000000000007]
      id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can7
      primitive_poses:
        - orientation: [0, 0, 0.4457500197122741, 0.8951574833103432]
          position: [1.054356175219133, 0.7425046160140619, 0.3800000000000001]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.640473402406237, 0.8044212174641612, 0.3800000000000001]
          orientation: [0, 0, 0.4457500197122741, 0.8951574833103432]
      id: Can8
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can9
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.4457500197122741, 0.8951574833103432]
          position: [0.6002640292723408, 0.5841680571195595, 0.3800000000000001]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.4457500197122741, 0.8951574833103432]
          position: [0.8543503372666211, 1.018841941520434, 0]
    - primitive_poses:
        - orientation: [0, 0, 0.4457500197122741, 0.8951574833103432]
          position: [0.8543503372666211, 1.018841941520434, 0.3]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.4457500197122741, 0.8951574833103432]
          position: [0.8543503372666211, 1.018841941520434, 0.6000000000000001]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.4457500197122741, 0.8951574833103432]
          position: [0.8543503372666211, 1.018841941520434, 0.9000000000000001]
    - primitive_poses:
        - position: [1.253366803097796, 0.7175350215939265, 0.12]
          orientation: [0, 0, 0.4457500197122741, 0.8951574833103432]
      id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [0.455333871435446, 1.320148861446941, 0.12]
          orientation: [0, 0, 0.4457500197122741, 0.8951574833103432]
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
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
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_model_name: panda
name: ""