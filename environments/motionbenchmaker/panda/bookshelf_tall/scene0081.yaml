robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
    wrench: []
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
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
name: ""
world:
  collision_objects:
    - primitive_poses:
        - position: [0.9463738783361081, -0.59670718752259, 0.6799999999999999]
          orientation: [0, 0, -0.2160470634246727, 0.9763829506835807]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can2
      primitive_poses:
        - position: [1.012956411942576, 0.02043776665105423, 0.6799999999999999]
          orientation: [0, 0, -0.2160470634246727, 0.9763829506835807]
    - primitive_poses:
        - orientation: [0, 0, -0.2160470634246727, 0.9763829506835807]
          position: [0.6689416907514215, -0.2447977327516281, 0.6799999999999999]
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, -0.2160470634246727, 0.9763829506835807]
          position: [0.8689846654528405, -0.7630179165105617, 0.08000000000000007]
      id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.9057528344755751, -0.2099445367010741, 0.08000000000000007]
          orientation: [0, 0, -0.2160470634246727, 0.9763829506835807]
      id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.7032148359553707, -0.1711441633300451, 0.08000000000000007]
          orientation: [0, 0, -0.2160470634246727, 0.9763829506835807]
    - id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.8944833827563368, -0.7082207412324091, 0.3800000000000001]
          orientation: [0, 0, -0.2160470634246727, 0.9763829506835807]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.9179522754049357, -0.1837277315596647, 0.3800000000000001]
          orientation: [0, 0, -0.2160470634246727, 0.9763829506835807]
    - id: Can9
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.5312370393475727, -0.5407273604964304, 0.3800000000000001]
          orientation: [0, 0, -0.2160470634246727, 0.9763829506835807]
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.122437518691319, -0.4553724239291276, 0]
          orientation: [0, 0, -0.2160470634246727, 0.9763829506835807]
      id: shelf_bottom
    - id: shelf_middle_bottom
      primitive_poses:
        - position: [1.122437518691319, -0.4553724239291276, 0.3]
          orientation: [0, 0, -0.2160470634246727, 0.9763829506835807]
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.2160470634246727, 0.9763829506835807]
          position: [1.122437518691319, -0.4553724239291276, 0.6000000000000001]
    - primitive_poses:
        - position: [1.122437518691319, -0.4553724239291276, 0.9000000000000001]
          orientation: [0, 0, -0.2160470634246727, 0.9763829506835807]
      id: shelf_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [0.9114928494182141, -0.9086960903147031, 0.12]
          orientation: [0, 0, -0.2160470634246727, 0.9763829506835807]
    - primitive_poses:
        - orientation: [0, 0, -0.2160470634246727, 0.9763829506835807]
          position: [1.333382187964423, -0.002048757543552077, 0.12]
      id: side_right
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
robot_model_name: panda