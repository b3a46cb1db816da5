name: ""
robot_state:
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_model_name: panda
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
        - position: [0.5115541035675603, -0.9909807295647343, 0.6799999999999999]
          orientation: [0, 0, -0.4429359012927279, 0.8965532819336499]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
    - primitive_poses:
        - position: [0.2760946513259835, -0.9192998834207518, 0.6799999999999999]
          orientation: [0, 0, -0.4429359012927279, 0.8965532819336499]
      id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.6840056913280346, -0.3554174013355212, 0.6799999999999999]
          orientation: [0, 0, -0.4429359012927279, 0.8965532819336499]
    - primitive_poses:
        - orientation: [0, 0, -0.4429359012927279, 0.8965532819336499]
          position: [0.4401632879943467, -1.045597278877987, 0.08000000000000007]
      id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.8750663388860633, -0.4610649347344157, 0.08000000000000007]
          orientation: [0, 0, -0.4429359012927279, 0.8965532819336499]
      id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.4429359012927279, 0.8965532819336499]
          position: [0.1787995990217643, -0.741918287090271, 0.08000000000000007]
    - primitive_poses:
        - orientation: [0, 0, -0.4429359012927279, 0.8965532819336499]
          position: [0.6077899373313993, -0.9173568450599491, 0.3800000000000001]
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.3726513977806529, -0.8454304891306637, 0.3800000000000001]
          orientation: [0, 0, -0.4429359012927279, 0.8965532819336499]
    - id: Can9
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.4429359012927279, 0.8965532819336499]
          position: [0.2900000686609817, -0.6568459162965978, 0.3800000000000001]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.4429359012927279, 0.8965532819336499]
          position: [0.7299071441042252, -0.9498406871562375, 0]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.4429359012927279, 0.8965532819336499]
          position: [0.7299071441042252, -0.9498406871562375, 0.3]
    - primitive_poses:
        - orientation: [0, 0, -0.4429359012927279, 0.8965532819336499]
          position: [0.7299071441042252, -0.9498406871562375, 0.6000000000000001]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - position: [0.7299071441042252, -0.9498406871562375, 0.9000000000000001]
          orientation: [0, 0, -0.4429359012927279, 0.8965532819336499]
      id: shelf_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, -0.4429359012927279, 0.8965532819336499]
          position: [0.3327915081139908, -1.253648474502236, 0.12]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, -0.4429359012927279, 0.8965532819336499]
          position: [1.127022780094459, -0.6460328998102387, 0.12]