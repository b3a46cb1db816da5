world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [0.7510854653081732, -1.046677508380298, 0.6799999999999999]
          orientation: [0, 0, -0.4661655458798629, 0.8846975097933358]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, -0.4661655458798629, 0.8846975097933358]
          position: [0.6761284852806368, -0.8555827617592275, 0.6799999999999999]
      id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, -0.4661655458798629, 0.8846975097933358]
          position: [0.7355263898222864, -0.5723946285842886, 0.6799999999999999]
      id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.4661655458798629, 0.8846975097933358]
          position: [0.6044121190596716, -1.147214568990528, 0.08000000000000007]
    - primitive_poses:
        - position: [0.9073854768233438, -0.6970679479233352, 0.08000000000000007]
          orientation: [0, 0, -0.4661655458798629, 0.8846975097933358]
      id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.4661655458798629, 0.8846975097933358]
          position: [0.5077916167282694, -0.7284951422169359, 0.08000000000000007]
    - id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.8534324019592056, -0.9765239294476746, 0.3800000000000001]
          orientation: [0, 0, -0.4661655458798629, 0.8846975097933358]
    - primitive_poses:
        - position: [0.6155395960853635, -0.897113339612216, 0.3800000000000001]
          orientation: [0, 0, -0.4661655458798629, 0.8846975097933358]
      id: Can8
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.4661655458798629, 0.8846975097933358]
          position: [0.5645358160492693, -0.6895999022000563, 0.3800000000000001]
      id: Can9
    - primitive_poses:
        - position: [0.7699423635326547, -1.154989028349126, 0]
          orientation: [0, 0, -0.4661655458798629, 0.8846975097933358]
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      id: shelf_bottom
    - primitive_poses:
        - orientation: [0, 0, -0.4661655458798629, 0.8846975097933358]
          position: [0.7699423635326547, -1.154989028349126, 0.3]
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      id: shelf_middle_bottom
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.7699423635326547, -1.154989028349126, 0.6000000000000001]
          orientation: [0, 0, -0.4661655458798629, 0.8846975097933358]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.4661655458798629, 0.8846975097933358]
          position: [0.7699423635326547, -1.154989028349126, 0.9000000000000001]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [0.357526865941289, -1.437678712183656, 0.12]
          orientation: [0, 0, -0.4661655458798629, 0.8846975097933358]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, -0.4661655458798629, 0.8846975097933358]
          position: [1.18235786112402, -0.8722993445145968, 0.12]
robot_model_name: panda
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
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
name: ""
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]