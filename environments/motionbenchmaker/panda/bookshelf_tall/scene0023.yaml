name: ""
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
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
        - position: [0.7720680416202572, 0.9415369702144207, 0.6799999999999999]
          orientation: [0, 0, 0.42880858571576, 0.9033953712613595]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.42880858571576, 0.9033953712613595]
          position: [0.7461940278660123, 0.704509376967754, 0.6799999999999999]
      id: Can2
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.2790323094088977, 0.8275931745463151, 0.6799999999999999]
          orientation: [0, 0, 0.42880858571576, 0.9033953712613595]
    - primitive_poses:
        - orientation: [0, 0, 0.42880858571576, 0.9033953712613595]
          position: [0.4644536220838402, 1.192564713060196, 0.08000000000000007]
      id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.4617435213540706, 0.9366342842092266, 0.08000000000000007]
          orientation: [0, 0, 0.42880858571576, 0.9033953712613595]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can5
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4793501508348977, 0.6641244539945022, 0.08000000000000007]
          orientation: [0, 0, 0.42880858571576, 0.9033953712613595]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7582060626158607, 0.9528489929280933, 0.3800000000000001]
          orientation: [0, 0, 0.42880858571576, 0.9033953712613595]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6722966254242082, 0.7648131109900008, 0.3800000000000001]
          orientation: [0, 0, 0.42880858571576, 0.9033953712613595]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.3687440091979075, 0.7543842348001506, 0.3800000000000001]
          orientation: [0, 0, 0.42880858571576, 0.9033953712613595]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.7672967225961908, 1.074501588380034, 0]
          orientation: [0, 0, 0.4288085857157601, 0.9033953712613595]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.7672967225961908, 1.074501588380034, 0.3]
          orientation: [0, 0, 0.4288085857157601, 0.9033953712613595]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.7672967225961908, 1.074501588380034, 0.6000000000000001]
          orientation: [0, 0, 0.4288085857157601, 0.9033953712613595]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [0.7672967225961908, 1.074501588380034, 0.9000000000000001]
          orientation: [0, 0, 0.4288085857157601, 0.9033953712613595]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [1.154680414088938, 0.7583783915635848, 0.12]
          orientation: [0, 0, 0.4288085857157601, 0.9033953712613595]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [0.3799130311034431, 1.390624785196484, 0.12]
          orientation: [0, 0, 0.4288085857157601, 0.9033953712613595]