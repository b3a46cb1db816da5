world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.6905266057235872, 0.7233069934598046]
          position: [0.1458611734667704, -1.268313990064652, 0.6799999999999999]
      id: Can1
    - id: Can2
      primitive_poses:
        - orientation: [0, 0, -0.6905266057235872, 0.7233069934598046]
          position: [0.3505452462243616, -1.058602352808954, 0.6799999999999999]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, -0.6905266057235872, 0.7233069934598046]
          position: [-0.2646768858521775, -0.8869309759604583, 0.6799999999999999]
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, -0.6905266057235872, 0.7233069934598046]
          position: [0.0381693237252573, -1.273310446956607, 0.08000000000000007]
      id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.6905266057235872, 0.7233069934598046]
          position: [-0.1655841622158344, -1.082548624937547, 0.08000000000000007]
    - primitive_poses:
        - position: [0.4698298379325978, -0.8528528986403016, 0.08000000000000007]
          orientation: [0, 0, -0.6905266057235872, 0.7233069934598046]
      id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4971615051899617, -1.252015106093417, 0.3800000000000001]
          orientation: [0, 0, -0.6905266057235872, 0.7233069934598046]
      id: Can7
    - id: Can8
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.1657414608328019, -1.067176484921973, 0.3800000000000001]
          orientation: [0, 0, -0.6905266057235872, 0.7233069934598046]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.09061394432898028, -0.8704469493477844, 0.3800000000000001]
          orientation: [0, 0, -0.6905266057235872, 0.7233069934598046]
    - primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.104879921769286, -1.370322921799457, 0]
          orientation: [0, 0, -0.6905266057235872, 0.7233069934598045]
      id: shelf_bottom
    - primitive_poses:
        - orientation: [0, 0, -0.6905266057235872, 0.7233069934598045]
          position: [0.104879921769286, -1.370322921799457, 0.3]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, -0.6905266057235872, 0.7233069934598045]
          position: [0.104879921769286, -1.370322921799457, 0.6000000000000001]
      id: shelf_middle_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.104879921769286, -1.370322921799457, 0.9000000000000001]
          orientation: [0, 0, -0.6905266057235872, 0.7233069934598045]
      id: shelf_top
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, -0.6905266057235872, 0.7233069934598045]
          position: [-0.3945828013206457, -1.393495928587319, 0.12]
    - primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      id: side_right
      primitive_poses:
        - position: [0.6043426448592176, -1.347149915011596, 0.12]
          orientation: [0, 0, -0.6905266057235872, 0.7233069934598045]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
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
robot_model_name: panda
robot_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]