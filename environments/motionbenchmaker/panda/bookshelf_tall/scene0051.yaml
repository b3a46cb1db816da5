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
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
name: ""
robot_model_name: panda
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [-0.2336094601901707, 1.315690270281711, 0.6799999999999999]
          orientation: [0, 0, 0.6585318206192606, 0.7525528826812649]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.2423887742828598, 1.050191787668491, 0.6799999999999999]
          orientation: [0, 0, 0.6585318206192606, 0.7525528826812649]
    - primitive_poses:
        - position: [-0.03179215691575194, 0.8851085034626753, 0.6799999999999999]
          orientation: [0, 0, 0.6585318206192606, 0.7525528826812649]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can3
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can4
      primitive_poses:
        - orientation: [0, 0, 0.6585318206192606, 0.7525528826812649]
          position: [-0.132585502467799, 1.302167712974337, 0.08000000000000007]
    - id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.6585318206192606, 0.7525528826812649]
          position: [0.4855704967660808, 1.017640709166671, 0.08000000000000007]
    - primitive_poses:
        - orientation: [0, 0, 0.6585318206192606, 0.7525528826812649]
          position: [0.3277950730155574, 0.8369759710082531, 0.08000000000000007]
      id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.6585318206192606, 0.7525528826812649]
          position: [0.4319690760158309, 1.226599285318141, 0.3800000000000001]
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can8
      primitive_poses:
        - orientation: [0, 0, 0.6585318206192606, 0.7525528826812649]
          position: [0.05145873047228029, 1.075748720076776, 0.3800000000000001]
    - id: Can9
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.05973791983085692, 0.8728567491653842, 0.3800000000000001]
          orientation: [0, 0, 0.6585318206192606, 0.7525528826812649]
    - primitive_poses:
        - orientation: [0, 0, 0.6585318206192607, 0.7525528826812649]
          position: [0.0989955491418638, 1.372061321945896, 0]
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      id: shelf_bottom
    - id: shelf_middle_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.0989955491418638, 1.372061321945896, 0.3]
          orientation: [0, 0, 0.6585318206192607, 0.7525528826812649]
    - id: shelf_middle_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.6585318206192607, 0.7525528826812649]
          position: [0.0989955491418638, 1.372061321945896, 0.6000000000000001]
    - primitive_poses:
        - position: [0.0989955491418638, 1.372061321945896, 0.9000000000000001]
          orientation: [0, 0, 0.6585318206192607, 0.7525528826812649]
      id: shelf_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - id: side_left
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.6585318206192607, 0.7525528826812649]
          position: [0.5945755690862301, 1.305725480714014, 0.12]
    - primitive_poses:
        - orientation: [0, 0, 0.6585318206192607, 0.7525528826812649]
          position: [-0.3965844708025026, 1.438397163177778, 0.12]
      id: side_right
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box