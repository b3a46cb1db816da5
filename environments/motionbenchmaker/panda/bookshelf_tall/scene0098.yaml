robot_model_name: panda
world:
  collision_objects:
    - primitive_poses:
        - position: [1.183400504199495, 0.5962544852281824, 0.6799999999999999]
          orientation: [0, 0, 0.1701374368185756, 0.9854203430987232]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
    - primitive_poses:
        - position: [1.050685726226467, 0.3726772026972847, 0.6799999999999999]
          orientation: [0, 0, 0.1701374368185756, 0.9854203430987232]
      id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can3
      primitive_poses:
        - orientation: [0, 0, 0.1701374368185756, 0.9854203430987232]
          position: [0.9096743832996648, 0.1724101693010051, 0.6799999999999999]
    - primitive_poses:
        - orientation: [0, 0, 0.1701374368185756, 0.9854203430987232]
          position: [1.140965721064682, 0.7154803783968782, 0.08000000000000007]
      id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [1.18899173861577, -0.01591104118105818, 0.08000000000000007]
          orientation: [0, 0, 0.1701374368185756, 0.9854203430987232]
      id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7954199421711298, 0.493422480092442, 0.08000000000000007]
          orientation: [0, 0, 0.1701374368185756, 0.9854203430987232]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [1.080408565536793, 0.8856233701173903, 0.3800000000000001]
          orientation: [0, 0, 0.1701374368185756, 0.9854203430987232]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.9591570382907346, 0.629838634040716, 0.3800000000000001]
          orientation: [0, 0, 0.1701374368185756, 0.9854203430987232]
    - primitive_poses:
        - position: [0.9892058648371895, -0.05104359246835738, 0.3800000000000001]
          orientation: [0, 0, 0.1701374368185756, 0.9854203430987232]
      id: Can9
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.1701374368185756, 0.9854203430987232]
          position: [1.322269970814256, 0.5043112682847668, 0]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.322269970814256, 0.5043112682847668, 0.3]
          orientation: [0, 0, 0.1701374368185756, 0.9854203430987232]
    - id: shelf_middle_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.1701374368185756, 0.9854203430987232]
          position: [1.322269970814256, 0.5043112682847668, 0.6000000000000001]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.1701374368185756, 0.9854203430987232]
          position: [1.322269970814256, 0.5043112682847668, 0.9000000000000001]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.1701374368185756, 0.9854203430987232]
          position: [1.489926862177954, 0.03325801569196155, 0.12]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [1.154613079450558, 0.975364520877572, 0.12]
          orientation: [0, 0, 0.1701374368185756, 0.9854203430987232]
name: ""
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
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world