robot_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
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
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, -0.6647399883136016, 0.7470747940714054]
          position: [0.4674502314505518, -1.250262032015565, 0.6799999999999999]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.1249890096371875, -1.118233028325691, 0.6799999999999999]
          orientation: [0, 0, -0.6647399883136016, 0.7470747940714054]
    - id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.2018571529855703, -0.92586422427751, 0.6799999999999999]
          orientation: [0, 0, -0.6647399883136016, 0.7470747940714054]
    - id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.1278864020958258, -1.290002843248015, 0.08000000000000007]
          orientation: [0, 0, -0.6647399883136016, 0.7470747940714054]
    - primitive_poses:
        - position: [0.3321681068817514, -1.064729701114208, 0.08000000000000007]
          orientation: [0, 0, -0.6647399883136016, 0.7470747940714054]
      id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, -0.6647399883136016, 0.7470747940714054]
          position: [0.3342053644284587, -0.863126213124126, 0.08000000000000007]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can6
    - id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.1156435898226521, -1.291435679284842, 0.3800000000000001]
          orientation: [0, 0, -0.6647399883136016, 0.7470747940714054]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.6647399883136016, 0.7470747940714054]
          position: [0.2858080616369662, -1.070155443338584, 0.3800000000000001]
    - primitive_poses:
        - orientation: [0, 0, -0.6647399883136016, 0.7470747940714054]
          position: [0.4273021167215805, -0.8522306461072688, 0.3800000000000001]
      id: Can9
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.132306964552615, -1.390168012162768, 0]
          orientation: [0, 0, -0.6647399883136016, 0.7470747940714054]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - position: [0.132306964552615, -1.390168012162768, 0.3]
          orientation: [0, 0, -0.6647399883136016, 0.7470747940714054]
      id: shelf_middle_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - primitive_poses:
        - orientation: [0, 0, -0.6647399883136016, 0.7470747940714054]
          position: [0.132306964552615, -1.390168012162768, 0.6000000000000001]
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      id: shelf_middle_top
    - primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      id: shelf_top
      primitive_poses:
        - orientation: [0, 0, -0.6647399883136016, 0.7470747940714054]
          position: [0.132306964552615, -1.390168012162768, 0.9000000000000001]
    - primitive_poses:
        - position: [-0.3643035253277973, -1.448288760099601, 0.12]
          orientation: [0, 0, -0.6647399883136016, 0.7470747940714054]
      id: side_left
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
    - id: side_right
      primitive_poses:
        - position: [0.6289174544330274, -1.332047264225935, 0.12]
          orientation: [0, 0, -0.6647399883136016, 0.7470747940714054]
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
robot_model_name: panda
name: ""
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world