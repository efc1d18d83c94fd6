<robot name="m"><link name="base"><visual><geometry><mesh filename="meshes/base.stl"/></geometry></visual></link></robot>
