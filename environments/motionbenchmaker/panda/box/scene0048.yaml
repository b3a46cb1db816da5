robot_model_name: panda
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
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    joint_names: [virtual_joint]
    wrench: []
name: ""
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, -0.09858644232209508, 0.9951284908946544]
          position: [0.5765973592527678, -0.2578289319631437, -0.3907363897633059]
      id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      primitive_poses:
        - position: [0.6060533410309293, -0.1106241369398492, -0.5007363897633059]
          orientation: [0, 0, -0.09858644232209508, 0.9951284908946544]
      id: base
    - id: side_back
      primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
      primitive_poses:
        - position: [0.9492498404041197, -0.1792984612393107, -0.1407363897633059]
          orientation: [0, 0, -0.09858644232209508, 0.9951284908946544]
    - primitive_poses:
        - orientation: [0.03774983159358693, 0.3810456292004187, -0.09107270076364053, 0.9192850166610621]
          position: [0.7041094837089837, -0.130245372453981, 0.4092636102366942]
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      id: side_cap
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.6]
      id: side_front
      primitive_poses:
        - position: [0.2628568416577388, -0.04194981264038763, -0.240736389763306]
          orientation: [0, 0, -0.09858644232209508, 0.9951284908946544]
    - id: side_left
      primitive_poses:
        - orientation: [0, 0, -0.09858644232209508, 0.9951284908946544]
          position: [0.5373790167314678, -0.4538206363130398, -0.1407363897633059]
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
    - id: side_right
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.09858644232209508, 0.9951284908946544]
          position: [0.6747276653303909, 0.2325723624333413, -0.1407363897633059]