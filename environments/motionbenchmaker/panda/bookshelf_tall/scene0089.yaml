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
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
      primitive_poses:
        - position: [0.5613396545726003, 0.9798284294951237, 0.6799999999999999]
          orientation: [0, 0, 0.3833317892776872, 0.9236107076735127]
    - id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.3833317892776872, 0.9236107076735127]
          position: [0.6196516015338368, 0.6392334601676898, 0.6799999999999999]
    - primitive_poses:
        - orientation: [0, 0, 0.3833317892776872, 0.9236107076735127]
          position: [0.3500587834122658, 0.625623948518562, 0.6799999999999999]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can3
    - primitive_poses:
        - position: [0.6213704711736281, 0.9199659141207818, 0.08000000000000007]
          orientation: [0, 0, 0.3833317892776872, 0.9236107076735127]
      id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can5
      primitive_poses:
        - orientation: [0, 0, 0.3833317892776872, 0.9236107076735127]
          position: [0.7431048591587219, 0.516126313688264, 0.08000000000000007]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6616427473930445, 0.3149135352626078, 0.08000000000000007]
          orientation: [0, 0, 0.3833317892776872, 0.9236107076735127]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.810097733813523, 0.7317677635538157, 0.3800000000000001]
          orientation: [0, 0, 0.3833317892776872, 0.9236107076735127]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7016753703598051, 0.5574396515803529, 0.3800000000000001]
          orientation: [0, 0, 0.3833317892776872, 0.9236107076735127]
    - primitive_poses:
        - position: [0.2108322654517973, 0.7644601337285084, 0.3800000000000001]
          orientation: [0, 0, 0.3833317892776872, 0.9236107076735127]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.8304003738739938, 0.8527452958808122, 0]
          orientation: [0, 0, 0.3833317892776871, 0.9236107076735127]
      id: shelf_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - primitive_poses:
        - position: [0.8304003738739938, 0.8527452958808122, 0.3]
          orientation: [0, 0, 0.3833317892776871, 0.9236107076735127]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.8304003738739938, 0.8527452958808122, 0.6000000000000001]
          orientation: [0, 0, 0.3833317892776871, 0.9236107076735127]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.3833317892776871, 0.9236107076735127]
          position: [0.8304003738739938, 0.8527452958808122, 0.9000000000000001]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [1.184449719042512, 0.4996885565516452, 0.12]
          orientation: [0, 0, 0.3833317892776871, 0.9236107076735127]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [0.4763510287054753, 1.205802035209979, 0.12]
          orientation: [0, 0, 0.3833317892776871, 0.9236107076735127]
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_model_name: panda
name: ""