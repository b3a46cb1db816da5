fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_model_name: panda
world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - position: [0.3303413301248789, -1.202046065798682, 0.6799999999999999]
          orientation: [0, 0, -0.5833936790790657, 0.8121895192691124]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
      primitive_poses:
        - position: [0.04708066556519261, -1.086440560965614, 0.6799999999999999]
          orientation: [0, 0, -0.5833936790790657, 0.8121895192691124]
    - primitive_poses:
        - position: [-0.03238769853374546, -0.902168932321855, 0.6799999999999999]
          orientation: [0, 0, -0.5833936790790657, 0.8121895192691124]
      id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can4
      primitive_poses:
        - position: [0.07774893037194663, -1.287154977940408, 0.08000000000000007]
          orientation: [0, 0, -0.5833936790790657, 0.8121895192691124]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4958981744628853, -0.935215227306307, 0.08000000000000007]
          orientation: [0, 0, -0.5833936790790657, 0.8121895192691124]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.2362066270851971, -0.9708440282466478, 0.08000000000000007]
          orientation: [0, 0, -0.5833936790790657, 0.8121895192691124]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.1052253213816287, -1.277897036091397, 0.3800000000000001]
          orientation: [0, 0, -0.5833936790790657, 0.8121895192691124]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.1629521543440963, -1.047398624755891, 0.3800000000000001]
          orientation: [0, 0, -0.5833936790790657, 0.8121895192691124]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.002023654583661993, -0.8905743125628598, 0.3800000000000001]
          orientation: [0, 0, -0.5833936790790657, 0.8121895192691124]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.3367092574730078, -1.305424362644392, 0]
          orientation: [0, 0, -0.5833936790790658, 0.8121895192691124]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.3367092574730078, -1.305424362644392, 0.3]
          orientation: [0, 0, -0.5833936790790658, 0.8121895192691124]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.3367092574730078, -1.305424362644392, 0.6000000000000001]
          orientation: [0, 0, -0.5833936790790658, 0.8121895192691124]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.3367092574730078, -1.305424362644392, 0.9000000000000001]
          orientation: [0, 0, -0.5833936790790658, 0.8121895192691124]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [-0.1371169742828574, -1.465076177854984, 0.12]
          orientation: [0, 0, -0.5833936790790658, 0.8121895192691124]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [0.8105354892288732, -1.145772547433801, 0.12]
          orientation: [0, 0, -0.5833936790790658, 0.8121895192691124]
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
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
    wrench: []