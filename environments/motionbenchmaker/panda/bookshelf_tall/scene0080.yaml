fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.2032777407821019, 0.9791211161559762]
          position: [1.118239012015037, 0.3841448120213569, 0.6799999999999999]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.2032777407821019, 0.9791211161559762]
          position: [0.9202987948580394, 0.3378754952076612, 0.6799999999999999]
      id: Can2
    - primitive_poses:
        - orientation: [0, 0, 0.2032777407821019, 0.9791211161559762]
          position: [0.6907139702692987, 0.3645320337883504, 0.6799999999999999]
      id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [1.033593651436182, 0.5792123393621154, 0.08000000000000007]
          orientation: [0, 0, 0.2032777407821019, 0.9791211161559762]
      id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.2032777407821019, 0.9791211161559762]
          position: [0.9334549099316574, 0.3075568714901762, 0.08000000000000007]
    - id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.6020823254135101, 0.5687860612734901, 0.08000000000000007]
          orientation: [0, 0, 0.2032777407821019, 0.9791211161559762]
    - primitive_poses:
        - position: [0.9567979260659705, 0.7561901696396731, 0.3800000000000001]
          orientation: [0, 0, 0.2032777407821019, 0.9791211161559762]
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.2032777407821019, 0.9791211161559762]
          position: [0.9034307395178586, 0.3767483858629129, 0.3800000000000001]
    - id: Can9
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.7232948316957142, 0.2894485556907873, 0.3800000000000001]
          orientation: [0, 0, 0.2032777407821019, 0.9791211161559762]
    - primitive_poses:
        - orientation: [0, 0, 0.2032777407821019, 0.9791211161559762]
          position: [1.169315531696893, 0.5176515439553731, 0]
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      id: shelf_bottom
    - primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - position: [1.169315531696893, 0.5176515439553731, 0.3]
          orientation: [0, 0, 0.2032777407821019, 0.9791211161559762]
      id: shelf_middle_bottom
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      id: shelf_middle_top
      primitive_poses:
        - position: [1.169315531696893, 0.5176515439553731, 0.6000000000000001]
          orientation: [0, 0, 0.2032777407821019, 0.9791211161559762]
    - primitive_poses:
        - position: [1.169315531696893, 0.5176515439553731, 0.9000000000000001]
          orientation: [0, 0, 0.2032777407821019, 0.9791211161559762]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: side_left
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.2032777407821019, 0.9791211161559762]
          position: [1.36834906014113, 0.05897338385284849, 0.12]
    - primitive_poses:
        - position: [0.970282003252656, 0.9763297040578977, 0.12]
          orientation: [0, 0, 0.2032777407821019, 0.9791211161559762]
      id: side_right
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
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
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    twist: []
    joint_names: [virtual_joint]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
name: ""
robot_model_name: panda