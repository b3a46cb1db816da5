fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
      primitive_poses:
        - position: [1.128976467998593, 0.3798651654440497, 0.6799999999999999]
          orientation: [0, 0, -0.03414999140816279, 0.9994167189350108]
    - primitive_poses:
        - position: [0.9117035849259287, 0.1342444398461048, 0.6799999999999999]
          orientation: [0, 0, -0.03414999140816279, 0.9994167189350108]
      id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.7195845905421567, 0.2562645792934652, 0.6799999999999999]
          orientation: [0, 0, -0.03414999140816279, 0.9994167189350108]
    - primitive_poses:
        - position: [1.085132379247888, -0.2609454429987769, 0.08000000000000007]
          orientation: [0, 0, -0.03414999140816279, 0.9994167189350108]
      id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.03414999140816279, 0.9994167189350108]
          position: [0.885951719018201, -0.2421362612034432, 0.08000000000000007]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.03414999140816279, 0.9994167189350108]
          position: [0.7105429184209273, 0.1241145089318738, 0.08000000000000007]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.03414999140816279, 0.9994167189350108]
          position: [1.08082875674239, -0.3238457571537182, 0.3800000000000001]
    - primitive_poses:
        - position: [0.899846922927048, -0.03904858564713051, 0.3800000000000001]
          orientation: [0, 0, -0.03414999140816279, 0.9994167189350108]
      id: Can8
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.7299201055015675, 0.4073250259449739, 0.3800000000000001]
          orientation: [0, 0, -0.03414999140816279, 0.9994167189350108]
      id: Can9
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: shelf_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.03414999140816279, 0.9994167189350108]
          position: [1.198526530363882, -0.06859798050381782, 0]
    - primitive_poses:
        - position: [1.198526530363882, -0.06859798050381782, 0.3]
          orientation: [0, 0, -0.03414999140816279, 0.9994167189350108]
      id: shelf_middle_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - primitive_poses:
        - position: [1.198526530363882, -0.06859798050381782, 0.6000000000000001]
          orientation: [0, 0, -0.03414999140816279, 0.9994167189350108]
      id: shelf_middle_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - primitive_poses:
        - position: [1.198526530363882, -0.06859798050381782, 0.9000000000000001]
          orientation: [0, 0, -0.03414999140816279, 0.9994167189350108]
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      id: shelf_top
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, -0.03414999140816279, 0.9994167189350108]
          position: [1.164396457999078, -0.5674317585906402, 0.12]
    - primitive_poses:
        - orientation: [0, 0, -0.03414999140816279, 0.9994167189350108]
          position: [1.232656602728687, 0.4302357975830046, 0.12]
      id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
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