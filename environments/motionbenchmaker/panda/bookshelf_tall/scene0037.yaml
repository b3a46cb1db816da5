world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.698188593369251, 0.7159138831515048]
          position: [-0.06712324563899058, 1.132867025123627, 0.6799999999999999]
      id: Can1
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can2
      primitive_poses:
        - position: [0.2559790228433867, 0.9247029430010635, 0.6799999999999999]
          orientation: [0, 0, 0.698188593369251, 0.7159138831515048]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.10238870483707, 0.7284910951036077, 0.6799999999999999]
          orientation: [0, 0, 0.698188593369251, 0.7159138831515048]
      id: Can3
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.2504604002771348, 1.137463884140338, 0.08000000000000007]
          orientation: [0, 0, 0.698188593369251, 0.7159138831515048]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can5
      primitive_poses:
        - position: [0.08427128749586515, 0.9290082146358786, 0.08000000000000007]
          orientation: [0, 0, 0.698188593369251, 0.7159138831515048]
    - primitive_poses:
        - orientation: [0, 0, 0.698188593369251, 0.7159138831515048]
          position: [-0.0201202114402068, 0.7315627922592017, 0.08000000000000007]
      id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [-0.2273347686599246, 1.136884049308569, 0.3800000000000001]
          orientation: [0, 0, 0.698188593369251, 0.7159138831515048]
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [-0.2788476301962771, 0.9381127874336078, 0.3800000000000001]
          orientation: [0, 0, 0.698188593369251, 0.7159138831515048]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.698188593369251, 0.7159138831515048]
          position: [0.1400723500071773, 0.727546243502607, 0.3800000000000001]
    - id: shelf_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - position: [-0.05021638957250953, 1.232474543693988, 0]
          orientation: [0, 0, 0.698188593369251, 0.7159138831515049]
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      id: shelf_middle_bottom
      primitive_poses:
        - position: [-0.05021638957250953, 1.232474543693988, 0.3]
          orientation: [0, 0, 0.698188593369251, 0.7159138831515049]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.698188593369251, 0.7159138831515049]
          position: [-0.05021638957250953, 1.232474543693988, 0.6000000000000001]
    - id: shelf_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - position: [-0.05021638957250953, 1.232474543693988, 0.9000000000000001]
          orientation: [0, 0, 0.698188593369251, 0.7159138831515049]
    - primitive_poses:
        - orientation: [0, 0, 0.698188593369251, 0.7159138831515049]
          position: [0.449626517478558, 1.219941855604921, 0.12]
      id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [-0.5500592966235771, 1.245007231783054, 0.12]
          orientation: [0, 0, 0.698188593369251, 0.7159138831515049]
robot_model_name: panda
name: ""
robot_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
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