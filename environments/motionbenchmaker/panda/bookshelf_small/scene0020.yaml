world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.695920137069146, 0.7181191842735168]
          position: [0.02745655301191549, 1.09069020026982, 0.01695594844116022]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.695920137069146, 0.7181191842735168]
          position: [-0.2692080356572121, 0.8999085815727036, 0.01695594844116022]
      id: Can2
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.695920137069146, 0.7181191842735168]
          position: [-0.2191488890387889, 0.6982378257749591, 0.01695594844116022]
      id: Can3
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      id: shelf_bottom
      primitive_poses:
        - orientation: [0, 0, 0.6959201370691459, 0.7181191842735168]
          position: [0.09012444984854123, 1.188771368754663, -0.06304405155883985]
    - primitive_poses:
        - orientation: [0, 0, 0.6959201370691459, 0.7181191842735168]
          position: [0.09012444984854123, 1.188771368754663, 0.2369559484411602]
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      id: shelf_top
    - primitives:
        - dimensions: [1.2, 0.04, 0.34]
          type: box
      id: side_left
      primitive_poses:
        - position: [0.5898780510001502, 1.173076205933002, 0.08695594844116006]
          orientation: [0, 0, 0.6959201370691459, 0.7181191842735168]
    - id: side_right
      primitive_poses:
        - orientation: [0, 0, 0.6959201370691459, 0.7181191842735168]
          position: [-0.4096291513030679, 1.204466531576324, 0.08695594844116006]
      primitives:
        - type: box
          dimensions: [1.2, 0.04, 0.34]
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
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    wrench: []
    twist: []
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world