<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro"><link name="a"/
></robot>
