robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
      primitive_poses:
        - orientation: [0, 0, -0.7054638093804394, 0.7087459443654256]
          position: [0.3927117225718764, -1.256418831360295, 0.6799999999999999]
    - id: Can2
      primitive_poses:
        - position: [-0.19607157987167, -1.05914961895108, 0.6799999999999999]
          orientation: [0, 0, -0.7054638093804394, 0.7087459443654256]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can3
      primitive_poses:
        - orientation: [0, 0, -0.7054638093804394, 0.7087459443654256]
          position: [-0.2322080135656696, -0.859315198110234, 0.6799999999999999]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, -0.7054638093804394, 0.7087459443654256]
          position: [0.3999039032630561, -1.256385447578364, 0.08000000000000007]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can4
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.3365148437482506, -1.056677524632454, 0.08000000000000007]
          orientation: [0, 0, -0.7054638093804394, 0.7087459443654256]
    - primitive_poses:
        - position: [0.4328634590922713, -0.8562281509454515, 0.08000000000000007]
          orientation: [0, 0, -0.7054638093804394, 0.7087459443654256]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can6
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.7054638093804394, 0.7087459443654256]
          position: [-0.04153631171757718, -1.258434470608372, 0.3800000000000001]
      id: Can7
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.7054638093804394, 0.7087459443654256]
          position: [-0.2398714111083012, -1.059352923633953, 0.3800000000000001]
      id: Can8
    - primitive_poses:
        - position: [-0.07757208127257857, -0.8585974280118548, 0.3800000000000001]
          orientation: [0, 0, -0.7054638093804394, 0.7087459443654256]
      id: Can9
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [-0.004856803013637806, -1.358265293417655, 0]
          orientation: [0, 0, -0.7054638093804394, 0.7087459443654256]
      id: shelf_bottom
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      id: shelf_middle_bottom
      primitive_poses:
        - position: [-0.004856803013637806, -1.358265293417655, 0.3]
          orientation: [0, 0, -0.7054638093804394, 0.7087459443654256]
    - id: shelf_middle_top
      primitive_poses:
        - position: [-0.004856803013637806, -1.358265293417655, 0.6000000000000001]
          orientation: [0, 0, -0.7054638093804394, 0.7087459443654256]
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      id: shelf_top
      primitive_poses:
        - orientation: [0, 0, -0.7054638093804394, 0.7087459443654256]
          position: [-0.004856803013637806, -1.358265293417655, 0.9000000000000001]
    - primitive_poses:
        - position: [-0.504851416808608, -1.360586107072094, 0.12]
          orientation: [0, 0, -0.7054638093804394, 0.7087459443654256]
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      id: side_left
    - primitive_poses:
        - position: [0.4951378107813323, -1.355944479763217, 0.12]
          orientation: [0, 0, -0.7054638093804394, 0.7087459443654256]
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      id: side_right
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
name: ""
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_model_name: panda