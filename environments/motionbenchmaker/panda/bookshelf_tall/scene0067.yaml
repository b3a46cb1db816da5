fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.1273689833683473, 0.991855403814343]
          position: [1.101102644450175, -0.2572073554354944, 0.6799999999999999]
      id: Can1
    - id: Can2
      primitive_poses:
        - position: [0.8713175433275503, -0.3455841213215313, 0.6799999999999999]
          orientation: [0, 0, -0.1273689833683473, 0.991855403814343]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can3
      primitive_poses:
        - position: [0.5973487801516781, -0.6031588021603975, 0.6799999999999999]
          orientation: [0, 0, -0.1273689833683473, 0.991855403814343]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [1.017420148497876, -0.5776629984311914, 0.08000000000000007]
          orientation: [0, 0, -0.1273689833683473, 0.991855403814343]
    - primitive_poses:
        - position: [0.933609924243426, -0.1070402687157441, 0.08000000000000007]
          orientation: [0, 0, -0.1273689833683473, 0.991855403814343]
      id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, -0.1273689833683473, 0.991855403814343]
          position: [0.5879952538630331, -0.638977407317842, 0.08000000000000007]
      id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [1.14270678602908, -0.09788751453888228, 0.3800000000000001]
          orientation: [0, 0, -0.1273689833683473, 0.991855403814343]
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can8
      primitive_poses:
        - orientation: [0, 0, -0.1273689833683473, 0.991855403814343]
          position: [0.9380747194977088, -0.08994268077010162, 0.3800000000000001]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.1273689833683473, 0.991855403814343]
          position: [0.7615541003874906, 0.02565276566707192, 0.3800000000000001]
    - primitive_poses:
        - position: [1.163357040752062, -0.4145927111501552, 0]
          orientation: [0, 0, -0.1273689833683473, 0.9918554038143431]
      id: shelf_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.1273689833683473, 0.9918554038143431]
          position: [1.163357040752062, -0.4145927111501552, 0.3]
    - primitive_poses:
        - position: [1.163357040752062, -0.4145927111501552, 0.6000000000000001]
          orientation: [0, 0, -0.1273689833683473, 0.9918554038143431]
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      id: shelf_middle_top
    - primitive_poses:
        - orientation: [0, 0, -0.1273689833683473, 0.9918554038143431]
          position: [1.163357040752062, -0.4145927111501552, 0.9000000000000001]
      id: shelf_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, -0.1273689833683473, 0.9918554038143431]
          position: [1.037025426319828, -0.8983698532258688, 0.12]
    - primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [1.289688655184297, 0.0691844309255585, 0.12]
          orientation: [0, 0, -0.1273689833683473, 0.9918554038143431]
      id: side_right
robot_model_name: panda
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
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]