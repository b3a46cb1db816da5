fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
      primitive_poses:
        - position: [0.7028939807086786, -0.9505882393489464, 0.6799999999999999]
          orientation: [0, 0, -0.3869159975428679, 0.9221149661758058]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5371494684075151, -0.833036142232699, 0.6799999999999999]
          orientation: [0, 0, -0.3869159975428679, 0.9221149661758058]
      id: Can2
    - primitive_poses:
        - orientation: [0, 0, -0.3869159975428679, 0.9221149661758058]
          position: [0.6385334439755254, -0.453211011254283, 0.6799999999999999]
      id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, -0.3869159975428679, 0.9221149661758058]
          position: [0.895869347023845, -0.7611204847568963, 0.08000000000000007]
      id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.4757637053820056, -0.8933061285343075, 0.08000000000000007]
          orientation: [0, 0, -0.3869159975428679, 0.9221149661758058]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6886520192347386, -0.404003414973796, 0.08000000000000007]
          orientation: [0, 0, -0.3869159975428679, 0.9221149661758058]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [1.136121827800507, -0.5252349469438437, 0.3800000000000001]
          orientation: [0, 0, -0.3869159975428679, 0.9221149661758058]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6519461237362837, -0.720326085321617, 0.3800000000000001]
          orientation: [0, 0, -0.3869159975428679, 0.9221149661758058]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5538685225042327, -0.5363370229840888, 0.3800000000000001]
          orientation: [0, 0, -0.3869159975428679, 0.9221149661758058]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.9343741748032992, -0.8634575182791432, 0]
          orientation: [0, 0, -0.3869159975428679, 0.9221149661758058]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.9343741748032992, -0.8634575182791432, 0.3]
          orientation: [0, 0, -0.3869159975428679, 0.9221149661758058]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.9343741748032992, -0.8634575182791432, 0.6000000000000001]
          orientation: [0, 0, -0.3869159975428679, 0.9221149661758058]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.9343741748032992, -0.8634575182791432, 0.9000000000000001]
          orientation: [0, 0, -0.3869159975428679, 0.9221149661758058]
    - primitive_poses:
        - position: [0.5775931428161794, -1.21375352912455, 0.12]
          orientation: [0, 0, -0.3869159975428679, 0.9221149661758058]
      id: side_left
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
    - primitive_poses:
        - orientation: [0, 0, -0.3869159975428679, 0.9221149661758058]
          position: [1.291155206790419, -0.5131615074337358, 0.12]
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      id: side_right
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
name: ""
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]