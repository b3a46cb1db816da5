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
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, -0.08462542481299658, 0.9964128348607418]
          position: [1.171802725354705, -0.164920377798949, 0.6799999999999999]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.9822318670212745, -0.08697883956985455, 0.6799999999999999]
          orientation: [0, 0, -0.08462542481299658, 0.9964128348607418]
      id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can3
      primitive_poses:
        - position: [0.7576173100446311, -0.2138582730544319, 0.6799999999999999]
          orientation: [0, 0, -0.08462542481299658, 0.9964128348607418]
    - primitive_poses:
        - orientation: [0, 0, -0.08462542481299658, 0.9964128348607418]
          position: [1.183909597651853, -0.09415897291524075, 0.08000000000000007]
      id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.9322230061837833, -0.3792671500964803, 0.08000000000000007]
          orientation: [0, 0, -0.08462542481299658, 0.9964128348607418]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.08462542481299658, 0.9964128348607418]
          position: [0.785299891390564, -0.05206104758048855, 0.08000000000000007]
      id: Can6
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.08462542481299658, 0.9964128348607418]
          position: [1.186936575945104, -0.07646710078461283, 0.3800000000000001]
    - id: Can8
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.9548348573057824, -0.2471069758464426, 0.3800000000000001]
          orientation: [0, 0, -0.08462542481299658, 0.9964128348607418]
    - primitive_poses:
        - orientation: [0, 0, -0.08462542481299658, 0.9964128348607418]
          position: [0.748502265604848, -0.2671332506296452, 0.3800000000000001]
      id: Can9
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - position: [1.250417413307506, -0.298404770103951, 0]
          orientation: [0, 0, -0.08462542481299658, 0.9964128348607418]
      id: shelf_bottom
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [1.250417413307506, -0.298404770103951, 0.3]
          orientation: [0, 0, -0.08462542481299658, 0.9964128348607418]
      id: shelf_middle_bottom
    - id: shelf_middle_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.08462542481299658, 0.9964128348607418]
          position: [1.250417413307506, -0.298404770103951, 0.6000000000000001]
    - primitive_poses:
        - position: [1.250417413307506, -0.298404770103951, 0.9000000000000001]
          orientation: [0, 0, -0.08462542481299658, 0.9964128348607418]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [1.166095553868293, -0.7912433075791709, 0.12]
          orientation: [0, 0, -0.08462542481299658, 0.9964128348607418]
    - primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [1.334739272746718, 0.1944337673712689, 0.12]
          orientation: [0, 0, -0.08462542481299658, 0.9964128348607418]
      id: side_right
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_model_name: panda