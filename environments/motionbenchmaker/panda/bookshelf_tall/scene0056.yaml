robot_model_name: panda
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
    twist: []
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
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, -0.6786600399732194, 0.7344525513221043]
          position: [-0.006451141722784506, -1.137670027453159, 0.6799999999999999]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
    - primitive_poses:
        - orientation: [0, 0, -0.6786600399732194, 0.7344525513221043]
          position: [-0.0451522339661494, -0.9401062868822971, 0.6799999999999999]
      id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.6786600399732194, 0.7344525513221043]
          position: [0.3998451050174142, -0.7042881513403371, 0.6799999999999999]
      id: Can3
    - primitive_poses:
        - orientation: [0, 0, -0.6786600399732194, 0.7344525513221043]
          position: [-0.3176195423673672, -1.162279490978994, 0.08000000000000007]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can4
    - id: Can5
      primitive_poses:
        - position: [0.3082016997593691, -0.9121604841410316, 0.08000000000000007]
          orientation: [0, 0, -0.6786600399732194, 0.7344525513221043]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.01584828440050436, -0.737164212288749, 0.08000000000000007]
          orientation: [0, 0, -0.6786600399732194, 0.7344525513221043]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5214071843722372, -1.095923146356188, 0.3800000000000001]
          orientation: [0, 0, -0.6786600399732194, 0.7344525513221043]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.6786600399732194, 0.7344525513221043]
          position: [0.4234884971301268, -0.9030427645106678, 0.3800000000000001]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.07627438630952899, -0.7419431485427456, 0.3800000000000001]
          orientation: [0, 0, -0.6786600399732194, 0.7344525513221043]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.09321436383785747, -1.230100005770133, 0]
          orientation: [0, 0, -0.6786600399732194, 0.7344525513221043]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.09321436383785747, -1.230100005770133, 0.3]
          orientation: [0, 0, -0.6786600399732194, 0.7344525513221043]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.6786600399732194, 0.7344525513221043]
          position: [0.09321436383785747, -1.230100005770133, 0.6000000000000001]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.09321436383785747, -1.230100005770133, 0.9000000000000001]
          orientation: [0, 0, -0.6786600399732194, 0.7344525513221043]
    - primitive_poses:
        - position: [-0.4052292340008349, -1.269520555913681, 0.12]
          orientation: [0, 0, -0.6786600399732194, 0.7344525513221043]
      id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [0.5916579616765497, -1.190679455626585, 0.12]
          orientation: [0, 0, -0.6786600399732194, 0.7344525513221043]
name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]