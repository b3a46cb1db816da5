fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
name: ""
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
    twist: []
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.1658016204403552, 0.9861591264392133]
          position: [1.134418892007916, 0.2774005046888746, 0.6799999999999999]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
    - id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7596164445207663, 0.7489273578266212, 0.6799999999999999]
          orientation: [0, 0, 0.1658016204403552, 0.9861591264392133]
    - primitive_poses:
        - orientation: [0, 0, 0.1658016204403552, 0.9861591264392133]
          position: [0.8210738790871849, -0.04027074503029549, 0.6799999999999999]
      id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.1658016204403552, 0.9861591264392133]
          position: [0.9582622788393258, 0.7864664250749942, 0.08000000000000007]
      id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.1658016204403552, 0.9861591264392133]
          position: [0.8027781389628668, 0.624196600852065, 0.08000000000000007]
      id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.1658016204403552, 0.9861591264392133]
          position: [0.7192389085709671, 0.2540168894834188, 0.08000000000000007]
      id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.1658016204403552, 0.9861591264392133]
          position: [0.9761688873871273, 0.7347190396239784, 0.3800000000000001]
    - primitive_poses:
        - position: [0.8969900748898859, 0.3519383812407121, 0.3800000000000001]
          orientation: [0, 0, 0.1658016204403552, 0.9861591264392133]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can9
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.1658016204403552, 0.9861591264392133]
          position: [0.5727690698070891, 0.6772925300509407, 0.3800000000000001]
    - id: shelf_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - position: [1.165276812237908, 0.494023505458712, 0]
          orientation: [0, 0, 0.1658016204403552, 0.9861591264392133]
    - primitive_poses:
        - position: [1.165276812237908, 0.494023505458712, 0.3]
          orientation: [0, 0, 0.1658016204403552, 0.9861591264392133]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      id: shelf_middle_top
      primitive_poses:
        - position: [1.165276812237908, 0.494023505458712, 0.6000000000000001]
          orientation: [0, 0, 0.1658016204403552, 0.9861591264392133]
    - primitive_poses:
        - position: [1.165276812237908, 0.494023505458712, 0.9000000000000001]
          orientation: [0, 0, 0.1658016204403552, 0.9861591264392133]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: side_left
      primitive_poses:
        - orientation: [0, 0, 0.1658016204403552, 0.9861591264392133]
          position: [1.328783593413575, 0.02151368279935967, 0.12]
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.1658016204403552, 0.9861591264392133]
          position: [1.001770031062241, 0.9665333281180644, 0.12]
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